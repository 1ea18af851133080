ft_add_test(generator_test LIBS ft::generator ft::engines THREADED)
ft_add_test(velocity_law_test LIBS ft::generator ft::engines THREADED)
ft_add_test(mesh_dir_test LIBS ft::generator ft::engines ft::scenes THREADED)
ft_add_test(write_faults_test LIBS ft::generator ft::engines THREADED)
ft_add_test(run_size_test LIBS ft::generator)
add_dependencies(run_size_test generate-dataset)

# export-tapvid read back with numpy.load and compared with the dataset (label: python)
ft_find_numpy_python(_ft_export_python)
if(_ft_export_python)
  add_test(NAME generator_tapvid_export_numpy
           COMMAND ${_ft_export_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_tapvid_export.py
                   --generate-dataset $<TARGET_FILE:generate-dataset>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/tapvid_export)
  set_tests_properties(generator_tapvid_export_numpy PROPERTIES
                       LABELS python SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
ft_add_test(outputs_test LIBS ft::generator ft::engines ft::dataset THREADED)
# separate runs of the tool: llvmpipe's rasteriser threads are fixed once per process
ft_add_test(rasterizer_threads_test LIBS ft::core)
add_dependencies(rasterizer_threads_test generate-dataset)

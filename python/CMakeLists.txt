# The Python package futuretracks (docs/python.md): the extension module _core (pybind11) and
# the pure-Python files, laid out in <build>/python/futuretracks/ so that
# PYTHONPATH=<build>/python imports it; `cmake --install` puts it into
# <prefix>/lib/python3.X/site-packages (a virtual environment's, for example).
set(FT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/futuretracks)
pybind11_add_module(ft_python_core MODULE
  module.cc py_arrays.cc py_score.cc py_dataset.cc py_generate.cc py_predictions.cc
  py_checkpoint.cc)
target_link_libraries(ft_python_core PRIVATE ft::benchmarks ft::generator ft::dataset ft::core
                                             ft::render)
target_compile_options(ft_python_core PRIVATE -Wall -Wextra)
# only the shared libraries it calls (not LibTorch or OpenCV, which other parts of the linked
# libraries use): a faster import
target_link_options(ft_python_core PRIVATE -Wl,--as-needed)
set_target_properties(ft_python_core PROPERTIES OUTPUT_NAME _core
                                                LIBRARY_OUTPUT_DIRECTORY ${FT_PYTHON_DIR})

set(_ft_py_files __init__.py __init__.pyi _dataset.py torch.py torch.pyi py.typed)
foreach(_f ${_ft_py_files})
  configure_file(futuretracks/${_f} ${FT_PYTHON_DIR}/${_f} COPYONLY)
endforeach()

set(FT_PYTHON_SITE lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
install(TARGETS ft_python_core LIBRARY DESTINATION ${FT_PYTHON_SITE}/futuretracks
        COMPONENT python)
foreach(_f ${_ft_py_files})
  install(FILES ${FT_PYTHON_DIR}/${_f} DESTINATION ${FT_PYTHON_SITE}/futuretracks
          COMPONENT python)
endforeach()

if(FT_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${CMAKE_BINARY_DIR}/tests/python)
endif()

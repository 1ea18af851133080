ft_add_test(generator_test LIBS ft::generator ft::engines)
ft_add_test(velocity_law_test LIBS ft::generator ft::engines)
ft_add_test(mesh_dir_test LIBS ft::generator ft::engines ft::scenes)
ft_add_test(preview_test LIBS ft::generator ft::engines)
ft_add_test(outputs_test LIBS ft::generator ft::engines ft::dataset)
# the preview helpers take OpenCV images
find_package(OpenCV REQUIRED COMPONENTS core)
ft_add_test(preview_overlays_test LIBS ft::generator ft::engines opencv_core)

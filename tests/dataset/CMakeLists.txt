ft_add_test(generator_test LIBS ft::dataset ft::engines)
ft_add_test(velocity_law_test LIBS ft::dataset ft::engines)
ft_add_test(manifest_test LIBS ft::dataset ft::engines)
ft_add_test(mesh_dir_test LIBS ft::dataset ft::engines ft::scenes)

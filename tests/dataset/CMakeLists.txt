ft_add_test(manifest_test LIBS ft::dataset ft::generator ft::engines)

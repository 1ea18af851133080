# The engine conformance suite: the same canonical cases on every compiled-in backend.
ft_add_test(conformance_test LIBS ft::engines ft::sim ft::scenes Threads::Threads)
ft_add_subdirectories(ode)
ft_add_test(mesh_conformance_test LIBS ft::engines ft::sim ft::scenes)

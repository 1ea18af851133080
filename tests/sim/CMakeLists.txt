# The engine conformance suite: the same canonical cases on every compiled-in backend.
ft_add_test(conformance_test LIBS ft::engines ft::sim ft::scenes Threads::Threads)
ft_add_subdirectories(ode bullet)
ft_add_test(mesh_conformance_test LIBS ft::engines ft::sim ft::scenes)
# collision events from each backend's contacts
ft_add_test(sim_contact_events_test SOURCES contact_events_test.cc LIBS ft::engines ft::sim ft::scenes)

# ODE-specific checks beyond the conformance suite (threads, collider fallbacks).
if(FT_WITH_ODE)
  ft_add_test(ode_engine_test LIBS ft::sim_ode ft::sim ft::scenes Threads::Threads)
endif()

# ft::sim: the engine interface and rollout checks. Backends (sim/bullet, sim/ode) build on it;
# ft::engines is the registry of the backends compiled into this build (core/config.h says
# which: FT_WITH_BULLET, FT_WITH_ODE).
ft_add_library(sim
  SOURCES engine.cc contact_events.cc rollout_check.cc future_rollout.cc
  PUBLIC_LIBS ft::scenes ft::core Eigen3::Eigen)
ft_add_library(engines SOURCES engine_registry.cc PUBLIC_LIBS ft::sim ft::core)
if(FT_WITH_BULLET)
  add_subdirectory(bullet)
  target_link_libraries(ft_engines PRIVATE ft::sim_bullet)
endif()
if(FT_WITH_ODE)
  add_subdirectory(ode)
  target_link_libraries(ft_engines PRIVATE ft::sim_ode)
endif()

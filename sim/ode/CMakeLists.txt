# ft::sim_ode: the ODE backend (PkgConfig::FT_ODE and FT_ODE_VERSION come from
# cmake/FtOptions.cmake).
ft_add_library(sim_ode
  SOURCES ode_engine.cc ode_contacts.cc
  PUBLIC_LIBS ft::sim
  PRIVATE_LIBS ft::scenes ft::core Eigen3::Eigen Threads::Threads PkgConfig::FT_ODE)
target_compile_definitions(ft_sim_ode PRIVATE FT_ODE_VERSION="${FT_ODE_VERSION}")

find_package(PkgConfig REQUIRED)
pkg_check_modules(FT_ODE REQUIRED IMPORTED_TARGET ode)
ft_add_library(sim_ode
  SOURCES ode_engine.cc
  PUBLIC_LIBS ft::sim
  PRIVATE_LIBS PkgConfig::FT_ODE)
target_compile_definitions(ft_sim_ode PRIVATE FT_ODE_VERSION="${FT_ODE_VERSION}")

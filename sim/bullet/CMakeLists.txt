include(FtBullet)
ft_add_library(sim_bullet
  SOURCES bullet_engine.cc
  PUBLIC_LIBS ft::sim
  PRIVATE_LIBS ft_bullet_float64)
target_compile_definitions(ft_sim_bullet PRIVATE FT_BULLET_VERSION="${FT_BULLET_VERSION}")

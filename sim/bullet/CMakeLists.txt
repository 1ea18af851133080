# ft::sim_bullet: the Bullet backend, on Debian's float64 Bullet build (ft_bullet_float64 and
# FT_BULLET_VERSION come from cmake/FtBullet.cmake, included by cmake/FtOptions.cmake).
ft_add_library(sim_bullet
  SOURCES bullet_engine.cc bullet_contacts.cc hull_shape.cc
  PUBLIC_LIBS ft::sim
  PRIVATE_LIBS ft::scenes ft::core Eigen3::Eigen ft_bullet_float64)
target_compile_definitions(ft_sim_bullet PRIVATE FT_BULLET_VERSION="${FT_BULLET_VERSION}")

# Bullet-specific checks beyond the conformance suite.
if(FT_WITH_BULLET)
  # the hull's support queries against Bullet's own scan of every vertex
  ft_add_test(bullet_hull_shape_test SOURCES hull_shape_test.cc
              LIBS ft::sim_bullet ft::core ft_bullet_float64)
endif()

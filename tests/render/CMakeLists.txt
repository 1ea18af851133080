# Tests of render/, one file per source file. Targets are prefixed with their folder: test
# target names are global to the build.
ft_add_test(render_camera_test SOURCES camera_test.cc LIBS ft::render)
ft_add_test(render_mesh_test SOURCES mesh_test.cc LIBS ft::render)
ft_add_test(render_mesh_bvh_test SOURCES mesh_bvh_test.cc LIBS ft::render)
ft_add_test(render_ray_cast_test SOURCES ray_cast_test.cc LIBS ft::render)
ft_add_test(render_osmesa_context_test SOURCES osmesa_context_test.cc
            LIBS ft::render Threads::Threads)
ft_add_test(render_renderer_test SOURCES renderer_test.cc LIBS ft::render)
ft_add_test(render_tracks_test SOURCES tracks_test.cc LIBS ft::render)
ft_add_test(render_rollout_renderer_test SOURCES rollout_renderer_test.cc
            LIBS ft::render Threads::Threads)
# the consistency criteria of render_test_util.h on real Bullet/ODE rollouts
ft_add_test(render_consistency_test SOURCES consistency_test.cc
            LIBS ft::render ft::engines ft::sim LABELS slow)
# depth and flow against exact ray casts and tracks, on Bullet and ODE rollouts
ft_add_test(render_depth_flow_test SOURCES depth_flow_test.cc LIBS ft::render ft::engines ft::sim)
# the label pass's masks against an independent analytic ray cast of spheres, cylinders, boxes
ft_add_test(render_silhouette_test SOURCES silhouette_test.cc
            LIBS ft::render ft::engines ft::sim)

# ft::render: camera, meshes, OSMesa context, renderer (rgb, ids, depth), exact tracks. Reads
# scenes and their trajectories (ft::scenes); no physics.
# OSMesa is loaded at run time (dlopen, see osmesa_context.h); only the GL headers are needed
# to build.
find_path(FT_GL_COREARB_DIR GL/glcorearb.h REQUIRED)
ft_add_library(render
  SOURCES camera.cc mesh.cc mesh_bvh.cc pose.cc ray_cast.cc osmesa_context.cc shaders.cc gl_objects.cc
          renderer.cc renderer_geometry.cc renderer_shadow.cc renderer_rgb.cc renderer_labels.cc
          tracks.cc rollout_renderer.cc depth_flow.cc
  PUBLIC_LIBS ft::scenes ft::core Eigen3::Eigen
  PRIVATE_LIBS Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(ft_render PRIVATE ${FT_GL_COREARB_DIR})

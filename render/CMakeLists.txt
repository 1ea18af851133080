# ft::render: camera, meshes, OSMesa context, renderer (rgb, ids, depth), exact tracks.
# OSMesa is loaded at run time (dlopen, see osmesa_context.h); only the GL headers are needed
# to build.
find_path(FT_GL_COREARB_DIR GL/glcorearb.h REQUIRED)
ft_add_library(render
  SOURCES camera.cc mesh.cc pose.cc ray_cast.cc osmesa_context.cc shaders.cc renderer.cc
          tracks.cc rollout_renderer.cc
  PUBLIC_LIBS ft::scenes ft::core
  PRIVATE_LIBS ${CMAKE_DL_LIBS})
target_include_directories(ft_render PRIVATE ${FT_GL_COREARB_DIR})

# ft::scenes: scene descriptions (shapes, presets, sampling, scene.json), their trajectories,
# and the mesh shapes (loading with assimp, convex hulls with Qhull).
find_package(assimp REQUIRED)
find_package(Qhull REQUIRED)
ft_add_library(scenes
  SOURCES shape.cc overlap.cc scene_spec.cc scene_json.cc preset.cc scene_sampler.cc
          triangle_mesh.cc procedural_meshes.cc mesh_loader.cc convex_hull.cc object_geometry.cc
          shape_pool.cc
  PUBLIC_LIBS ft::core Eigen3::Eigen
  PRIVATE_LIBS assimp::assimp Qhull::qhull_r)

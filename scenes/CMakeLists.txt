ft_add_library(scenes
  SOURCES shape.cc overlap.cc scene_spec.cc scene_json.cc preset.cc scene_sampler.cc
  PUBLIC_LIBS ft::core Eigen3::Eigen)

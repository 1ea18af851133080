ft_add_library(dataset
  SOURCES generate_config.cc scene_generator.cc manifest.cc generator.cc
  PUBLIC_LIBS ft::scenes ft::sim
  PRIVATE_LIBS ft::engines)

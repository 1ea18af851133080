# ft::generator: generate-dataset's pipeline: sample a scene, roll out its futures on an
# engine, render frames and exact tracks, write the files of the dataset format.
# export-tapvid writes .npz archives through minizip (libminizip-dev)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)
ft_add_library(generator
  SOURCES generate_config.cc outputs.cc future_outputs.cc scene_generator.cc resume.cc generator.cc
          flow_colours.cc npz_writer.cc tapvid_export.cc run_size.cc
  PUBLIC_LIBS ft::dataset ft::scenes ft::sim
  PRIVATE_LIBS ft::engines ft::render ft::metrics PkgConfig::MINIZIP)

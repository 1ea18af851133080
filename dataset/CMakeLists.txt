find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
ft_add_library(dataset
  SOURCES generate_config.cc scene_generator.cc manifest.cc generator.cc preview.cc
  PUBLIC_LIBS ft::scenes ft::sim
  PRIVATE_LIBS ft::engines ft::render opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

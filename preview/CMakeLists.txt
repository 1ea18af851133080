# ft::preview: `generate-dataset preview`, an MP4 and a trajectory picture of one generated
# scene (docs/generator.md), drawn with OpenCV. Its OpenCV video writer pulls in some 200
# shared libraries, so the programs reach it only through libft_preview_writer.so, loaded on
# demand by the preview command (preview_library.h); nothing else links OpenCV for it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
ft_add_library(preview
  SOURCES preview.cc preview_overlays.cc
  PUBLIC_LIBS ft::dataset opencv_core
  PRIVATE_LIBS ft::generator opencv_imgproc opencv_imgcodecs opencv_videoio)
ft_add_module(ft_preview_writer SOURCES preview_library.cc LIBS ft::preview)

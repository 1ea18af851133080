# ft::viewer: `generate-dataset view`, a static page for looking at a split in a browser
# (docs/generator.md, "The viewer"): the data scripts of each scene and future, the depth and
# flow pictures, and the page itself, built from page/ into one string at build time.
set(_page_dir ${CMAKE_CURRENT_SOURCE_DIR}/page)
set(_page_cc ${CMAKE_BINARY_DIR}/generated/viewer/viewer_page.cc)
add_custom_command(
  OUTPUT ${_page_cc}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated/viewer
  COMMAND ${CMAKE_COMMAND} -DFT_PAGE_DIR=${_page_dir} -DFT_PAGE_OUT=${_page_cc}
          -P ${PROJECT_SOURCE_DIR}/cmake/FtEmbedPage.cmake
  DEPENDS ${_page_dir}/viewer.html ${_page_dir}/viewer.css ${_page_dir}/load.js
          ${_page_dir}/draw.js ${_page_dir}/details.js ${_page_dir}/viewer.js
          ${PROJECT_SOURCE_DIR}/cmake/FtEmbedPage.cmake
  COMMENT "futuretracks: the viewer's page"
  VERBATIM)
ft_add_library(viewer
  SOURCES viewer.cc viewer_layout.cc scene_data.cc track_codec.cc field_images.cc ${_page_cc}
  PUBLIC_LIBS ft::dataset
  PRIVATE_LIBS ft::metrics ft::generator)

# Thin mains: parse flags into config structs, call the libraries, map errors to exit codes.
# ft_add_tool(name SOURCES ... LIBS ...) builds build/bin/<name>.
# They link with --as-needed: a shared library that none of the linked code calls (the video
# writer's, for example) is not loaded at start-up.
function(ft_add_tool name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} CLI11::CLI11)
  target_link_options(${name} PRIVATE -Wl,--as-needed)
endfunction()

# `generate-dataset preview` loads the previews (OpenCV's video writer) from
# libft_preview_writer.so (preview/preview_library.h): the tool does not link ft::preview
ft_add_tool(generate-dataset SOURCES generate_dataset.cc LIBS ft::generator ft::viewer)
add_dependencies(generate-dataset ft_preview_writer)
ft_add_tool(run-benchmark SOURCES run_benchmark.cc LIBS ft::benchmarks ft::reports)
if(FT_WITH_TORCH)
  ft_add_tool(train-forecaster SOURCES train_forecaster.cc LIBS ft::model ft::dataset)
endif()

# Thin mains: parse flags into config structs, call the libraries, map errors to exit codes.
# ft_add_tool(name SOURCES ... LIBS ...) builds build/bin/<name>.
function(ft_add_tool name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} CLI11::CLI11)
endfunction()

ft_add_tool(generate-dataset SOURCES generate_dataset.cc LIBS ft::generator)
ft_add_tool(run-benchmark SOURCES run_benchmark.cc LIBS ft::benchmarks ft::reports)
if(FT_WITH_TORCH)
  ft_add_tool(train-forecaster SOURCES train_forecaster.cc LIBS ft::model ft::dataset)
endif()

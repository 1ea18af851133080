# Speed of the built-in forecaster: sampling 64 futures, one training step per stage.
if(NOT TARGET ft_model)
  return()
endif()
find_package(Torch QUIET)  # imported targets are directory-scoped
ft_add_bench(model_bench SOURCES model_bench.cc LIBS ft::model ${TORCH_LIBRARIES})
target_compile_definitions(model_bench PRIVATE FT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

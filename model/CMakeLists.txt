# ft::model: the built-in forecaster on the LibTorch C++ API (Debian: libtorch-dev).
# Without LibTorch the folder is skipped and the rest of the suite builds as usual.
find_package(Torch QUIET)
if(NOT Torch_FOUND)
  message(STATUS "futuretracks: LibTorch not found, skipping model/ (the built-in forecaster)")
  return()
endif()
message(STATUS "futuretracks: building model/ with LibTorch ${Torch_VERSION}")

ft_add_library(model
  SOURCES model_config.cc layers.cc image_encoder.cc trajectory_vae.cc denoiser.cc motion_mask.cc network.cc
          track_model.cc train_data.cc trainer.cc
  PUBLIC_LIBS ft::core
  PRIVATE_LIBS ${TORCH_LIBRARIES})
target_compile_definitions(ft_model PRIVATE FT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the internal headers (layers.h, network.h, ...) include LibTorch: tests and benchmarks of
# the internals call find_package(Torch) themselves (its imported targets are folder-scoped)

add_executable(train-forecaster ${PROJECT_SOURCE_DIR}/tools/train_forecaster.cc)
target_link_libraries(train-forecaster PRIVATE ft::model CLI11::CLI11)

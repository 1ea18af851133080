# ft::model: the track model on the LibTorch C++ API (Debian: libtorch-dev). The folder is
# added only when the build has LibTorch (FT_WITH_TORCH, cmake/FtOptions.cmake).
ft_add_library(model
  SOURCES model_config.cc layers.cc image_encoder.cc trajectory_vae.cc denoiser.cc motion_mask.cc
          network.cc track_model.cc shipped_models.cc sample_split.cc train_data.cc train_config.cc
          train_stages.cc stage_loop.cc vae_stage.cc denoiser_stage.cc trainer.cc
  PUBLIC_LIBS ft::core ft::dataset
  PRIVATE_LIBS ${TORCH_LIBRARIES})
# the internal headers (layers.h, network.h, ...) include LibTorch: tests and benchmarks of
# the internals link ${TORCH_LIBRARIES} themselves

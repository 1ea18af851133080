ft_add_test(model_config_test LIBS ft::model)
ft_add_test(track_model_test LIBS ft::model ft::dataset ${TORCH_LIBRARIES})
# the training batches (flip augmentation)
ft_add_test(train_data_test LIBS ft::model ${TORCH_LIBRARIES})
# the network's building blocks (the sampler's integrator)
ft_add_test(network_test LIBS ft::model ${TORCH_LIBRARIES})
ft_add_test(trainer_test LIBS ft::model ft::dataset ${TORCH_LIBRARIES} THREADED)
ft_add_test(trainer_slow_test LIBS ft::model ft::dataset ${TORCH_LIBRARIES} LABELS slow)
# the checkpoints shipped in model/checkpoints load, fit the defaults and sample
ft_add_test(shipped_checkpoint_test LIBS ft::model ${TORCH_LIBRARIES})
# the list of shipped checkpoints: names, the model each must hold, the refusals
ft_add_test(shipped_models_test LIBS ft::model)
# train-forecaster sample's library side: the scene seeds, frame 1 of 2-frame checkpoints
ft_add_test(sample_split_test LIBS ft::model ft::dataset ft::core)
add_dependencies(sample_split_test train-forecaster generate-dataset)
# the model's building blocks and training recipe, one program (a file per source): the
# recipe's JSON and checks; the stage table and what resuming a stage compares; the
# transformers' blocks (attention, the factorised block, time embedding, patchify); the motion
# mask (which points move, the gate, the pixel-aligned features); the trajectory VAE (shapes,
# the posterior mean, the decoder's units and gate); the denoiser (zero output at
# initialisation, its time, image and frame conditioning); the image encoder (tokens, stages,
# frame embeddings, the frames' conversion); its cases take milliseconds, LibTorch's loading a
# second, so it runs as one process
ft_add_test(model_blocks_test
            SOURCES train_config_test.cc train_stages_test.cc layers_test.cc motion_mask_test.cc
                    trajectory_vae_test.cc denoiser_test.cc image_encoder_test.cc
            LIBS ft::model ${TORCH_LIBRARIES} ONE_PROCESS)

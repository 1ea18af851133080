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
# the training recipe's JSON and checks; the stage table and what resuming a stage compares
ft_add_test(train_config_test LIBS ft::model)
ft_add_test(train_stages_test LIBS ft::model)
# the transformers' building blocks: attention, the factorised block, time embedding, patchify
ft_add_test(layers_test LIBS ft::model ${TORCH_LIBRARIES})
# the motion mask: which points move, the gate, the pixel-aligned features
ft_add_test(motion_mask_test LIBS ft::model ${TORCH_LIBRARIES})
# the trajectory VAE: shapes, the posterior mean, the decoder's units and gate
ft_add_test(trajectory_vae_test LIBS ft::model ${TORCH_LIBRARIES})
# the denoiser: zero output at initialisation, its time, image and frame conditioning
ft_add_test(denoiser_test LIBS ft::model ${TORCH_LIBRARIES})
# the image encoder's tokens and stages, frame embeddings, the frames' conversion
ft_add_test(image_encoder_test LIBS ft::model ${TORCH_LIBRARIES})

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

# Speed of the track model: sampling 64 futures, one training step per stage.
ft_add_bench(model_bench SOURCES model_bench.cc LIBS ft::model ${TORCH_LIBRARIES})

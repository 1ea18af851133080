ft_add_bench(pipeline_bench LIBS ft::generator)

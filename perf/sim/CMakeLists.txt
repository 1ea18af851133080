ft_add_bench(sim_bench LIBS ft::engines ft::scenes)

# Per-stage render costs and full-pipeline rollouts/s (physics from the compiled-in engines).
ft_add_bench(render_bench LIBS ft::render ft::engines ft::sim)

ft_add_test(preview_test LIBS ft::preview ft::generator ft::engines THREADED)
# the preview helpers take OpenCV images
ft_add_test(preview_overlays_test LIBS ft::preview ft::generator ft::engines THREADED)

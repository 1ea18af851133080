# Tests of ft::viewer: how the data scripts hold the arrays, the folder's names, the depth and
# flow pictures, and the whole writer on a generated dataset (the page in a browser:
# tests/tools/generate_dataset_view_browser_test.cc).
ft_add_test(track_codec_test LIBS ft::viewer ft::core)
ft_add_test(viewer_layout_test LIBS ft::viewer)
ft_add_test(field_images_test LIBS ft::viewer ft::core)
ft_add_test(viewer_test LIBS ft::viewer ft::generator ft::metrics ft::core)

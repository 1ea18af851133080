ft_add_test(layout_test LIBS ft::dataset)
ft_add_test(scene_files_test LIBS ft::dataset ft::generator ft::engines)
ft_add_test(manifest_test LIBS ft::dataset ft::generator ft::engines)
ft_add_test(dataset_data_identity_test SOURCES data_identity_test.cc LIBS ft::dataset)
# the typed manifest entries: a scene's entry and config.frames, written and parsed
ft_add_test(dataset_entries_test SOURCES scene_entry_test.cc frames_kept_test.cc LIBS ft::dataset)

# ft::dataset: the dataset format (docs/format.md), read and write side: the file layout, the
# manifest, typed and checked loads of every scene file. Depends on core only, so every
# reader (benchmarks, model, tools) uses it without pulling in sim or render.
ft_add_library(dataset
  SOURCES layout.cc frames_kept.cc manifest_fields.cc scene_entry.cc manifest.cc scene_files.cc
          data_identity.cc
  PUBLIC_LIBS ft::core)

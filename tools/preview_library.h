#pragma once
// `generate-dataset preview` writes MP4 videos with OpenCV's video writer, whose libraries
// (FFmpeg, GStreamer, GDAL through imgcodecs: some 200 shared libraries) take longer to load
// than most commands take to run. The preview writer therefore lives in its own shared library,
// libft_preview.so (preview_library.cc with ft::generator's previews), loaded on demand
// (core/shared_library.h) by the preview command only.
#include "generator/preview.h"

namespace ft::tools {

struct PreviewApi {
  // generator::WritePreview
  generator::PreviewFiles (*write_preview)(const std::filesystem::path& scene_dir,
                                           const std::filesystem::path& out_dir,
                                           const generator::PreviewOptions& options);
};

inline constexpr const char* kPreviewLibrary = "libft_preview.so";
inline constexpr const char* kPreviewEntry = "ft_preview_api";

}  // namespace ft::tools

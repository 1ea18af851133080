#pragma once
// `generate-dataset preview` writes MP4 videos with OpenCV's video writer, whose libraries
// (FFmpeg, GStreamer, GDAL through imgcodecs: some 200 shared libraries) take longer to load
// than most commands take to run. The preview writer therefore lives in its own shared library,
// libft_preview_writer.so (preview_library.cc with the previews of ft::preview), loaded on demand
// (core/shared_library.h) by the preview command only.
#include "preview/preview.h"

namespace ft::preview {

struct PreviewApi {
  // WritePreview
  PreviewFiles (*write_preview)(const std::filesystem::path& scene_dir,
                                const std::filesystem::path& out_dir,
                                const PreviewOptions& options);
};

inline constexpr const char* kPreviewLibrary = "libft_preview_writer.so";
inline constexpr const char* kPreviewEntry = "ft_preview_api";

}  // namespace ft::preview

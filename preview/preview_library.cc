// libft_preview_writer.so: preview::WritePreview behind preview/preview_library.h.
#include "preview/preview_library.h"

#include "core/shared_library.h"
#include "core/version.h"

namespace {

const ft::preview::PreviewApi kApi{&ft::preview::WritePreview};

}  // namespace

FT_LIBRARY_EXPORT const char* ft_library_version() { return ft::kVersion; }

FT_LIBRARY_EXPORT const ft::preview::PreviewApi* ft_preview_api() { return &kApi; }

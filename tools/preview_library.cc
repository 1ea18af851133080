// libft_preview.so: generator::WritePreview behind tools/preview_library.h.
#include "tools/preview_library.h"

#include "core/shared_library.h"
#include "core/version.h"

namespace {

const ft::tools::PreviewApi kApi{&ft::generator::WritePreview};

}  // namespace

FT_LIBRARY_EXPORT const char* ft_library_version() { return ft::kVersion; }

FT_LIBRARY_EXPORT const ft::tools::PreviewApi* ft_preview_api() { return &kApi; }

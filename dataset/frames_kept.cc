#include "dataset/frames_kept.h"

#include "core/error.h"

namespace ft::dataset {

const char* FramesKeptName(FramesKept f) {
  switch (f) {
    case FramesKept::kAll:
      return "all";
    case FramesKept::kFirst:
      return "first";
    case FramesKept::kNone:
      return "none";
  }
  FT_CHECK(false);
}

FramesKept FramesKeptFromName(const std::string& name, const std::string& where) {
  if (name == "all") return FramesKept::kAll;
  if (name == "first") return FramesKept::kFirst;
  if (name == "none") return FramesKept::kNone;
  throw InputError(where + ": expected all, first or none, got '" + name + "'");
}

}  // namespace ft::dataset

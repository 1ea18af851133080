#pragma once
// Which rendered frames a split keeps on disk (generate-dataset --frames, a manifest's
// config.frames): frame 0's image.png and mask.png always are, once rendering is part of the
// build; "all" keeps every frame's PNGs (frames/fFFF/...).
#include <string>

namespace ft::dataset {

enum class FramesKept { kAll, kFirst, kNone };

// "all", "first" or "none".
const char* FramesKeptName(FramesKept f);
// Parses "all" / "first" / "none"; ft::InputError "<where>: expected all, first or none, got
// '<name>'" otherwise (`where` names the flag or the field).
FramesKept FramesKeptFromName(const std::string& name, const std::string& where = "--frames");

}  // namespace ft::dataset

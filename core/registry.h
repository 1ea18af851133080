#pragma once
// A closed, explicit registry: one sorted list of {name, factory}, written out in one place
// (see sim/engine_registry.cc). Lookup of an unknown name throws and lists the valid names.
// There is no self-registration through static initialisers.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace ft {

template <typename Factory>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;
    Factory factory;
  };

  // `what` names the kind of thing registered, for messages ("engine", "forecaster").
  Registry(std::string what, std::vector<Entry> entries)
      : what_(std::move(what)), entries_(std::move(entries)) {
    std::sort(entries_.begin(), entries_.end(),
              [](const Entry& a, const Entry& b) { return a.name < b.name; });
    for (std::size_t i = 1; i < entries_.size(); ++i) {
      FT_CHECK_MSG(entries_[i - 1].name != entries_[i].name,
                   "duplicate " << what_ << " '" << entries_[i].name << "'");
    }
  }

  // The entry called `name`; throws ft::InputError listing the valid names otherwise.
  const Entry& Find(const std::string& name) const {
    for (const auto& e : entries_) {
      if (e.name == name) return e;
    }
    throw InputError("unknown " + what_ + " '" + name + "' (valid: " + NamesJoined() + ")");
  }

  bool Contains(const std::string& name) const {
    return std::any_of(entries_.begin(), entries_.end(),
                       [&](const Entry& e) { return e.name == name; });
  }

  const std::vector<Entry>& entries() const { return entries_; }

  // "a, b, c" (or "none compiled in").
  std::string NamesJoined() const {
    if (entries_.empty()) return "none compiled in";
    std::string out;
    for (const auto& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out;
  }

 private:
  std::string what_;
  std::vector<Entry> entries_;
};

}  // namespace ft

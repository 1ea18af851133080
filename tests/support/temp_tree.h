#pragma once
// Helpers shared by the tests that write files: temporary folders and whole-tree byte
// comparison.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <string>

#include "core/atomic_file.h"

namespace ft::test_support {

// A fresh temporary directory, removed when the object goes away.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("ft_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A fresh folder under the system temp dir named after `prefix`, the process and the running
// test (removed first; left in place afterwards for a look at what a failed test wrote).
inline std::filesystem::path FreshTempDir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = prefix + "_" + std::to_string(::getpid());
  if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Every regular file under `root`, by relative path, with its bytes.
inline std::map<std::string, std::string> ReadTree(const std::filesystem::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) {
      files[std::filesystem::relative(e.path(), root).generic_string()] = ReadFile(e.path());
    }
  }
  return files;
}

// The relative paths that differ between two trees read by ReadTree(): missing on either side
// or with other bytes, at most `limit` of them, one per line ("" when the trees are equal).
inline std::string TreeDifferences(const std::map<std::string, std::string>& a,
                                   const std::map<std::string, std::string>& b, int limit = 10) {
  std::string out;
  int n = 0;
  auto note = [&](const std::string& path, const char* what) {
    if (n++ < limit) out += path + ": " + what + "\n";
  };
  for (const auto& [path, bytes] : a) {
    const auto it = b.find(path);
    if (it == b.end()) {
      note(path, "only in the first");
    } else if (it->second != bytes) {
      note(path, "differs");
    }
  }
  for (const auto& [path, bytes] : b) {
    if (a.count(path) == 0) note(path, "only in the second");
  }
  return out;
}

}  // namespace ft::test_support

#pragma once
// SHA-256 checksums (OpenSSL) for dataset manifests.
#include <filesystem>
#include <string>
#include <string_view>

namespace ft {

// Lower-case hex SHA-256 of `bytes`.
std::string Sha256Hex(std::string_view bytes);
// Lower-case hex SHA-256 of a file's contents (ft::IoError if unreadable).
std::string Sha256File(const std::filesystem::path& path);

}  // namespace ft

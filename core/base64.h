#pragma once
// Base64 (RFC 4648, the standard alphabet, with padding) through OpenSSL: inline images of the
// HTML leaderboard, binary arrays in the viewer's data scripts.
#include <string>
#include <string_view>

namespace ft {

// The base64 text of `bytes`.
std::string Base64(std::string_view bytes);

// The bytes of base64 `text` (padded, no line breaks). Throws ft::InputError naming `where`
// when `text` is not such base64.
std::string DecodeBase64(std::string_view text, const std::string& where = "<memory>");

}  // namespace ft

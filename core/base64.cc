#include "core/base64.h"

#include <openssl/evp.h>

#include "core/error.h"

namespace ft {

std::string Base64(std::string_view bytes) {
  std::string out((bytes.size() + 2) / 3 * 4, '\0');
  if (bytes.empty()) return out;
  // EVP_EncodeBlock writes a terminating NUL beyond the text
  std::string buffer(out.size() + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(buffer.data()),
                                reinterpret_cast<const unsigned char*>(bytes.data()),
                                static_cast<int>(bytes.size()));
  FT_CHECK(n == static_cast<int>(out.size()));
  buffer.resize(out.size());
  return buffer;
}

std::string DecodeBase64(std::string_view text, const std::string& where) {
  if (text.size() % 4 != 0) {
    throw InputError(where + ": not base64 (length " + std::to_string(text.size()) +
                     ", not a multiple of 4)");
  }
  std::string out(text.size() / 4 * 3, '\0');
  if (text.empty()) return out;
  const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                reinterpret_cast<const unsigned char*>(text.data()),
                                static_cast<int>(text.size()));
  if (n < 0) throw InputError(where + ": not base64");
  // EVP_DecodeBlock counts the padding's bytes as zeros
  std::size_t padding = 0;
  if (text.back() == '=') ++padding;
  if (text.size() >= 2 && text[text.size() - 2] == '=') ++padding;
  out.resize(static_cast<std::size_t>(n) - padding);
  return out;
}

}  // namespace ft

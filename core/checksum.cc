#include "core/checksum.h"

#include <openssl/evp.h>

#include <memory>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/regular_file.h"

namespace ft {
struct Sha256::Context {
  struct Deleter {
    void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
  };
  std::unique_ptr<EVP_MD_CTX, Deleter> md{EVP_MD_CTX_new()};
};

Sha256::Sha256() : ctx_(std::make_unique<Context>()) {
  FT_CHECK(ctx_->md != nullptr);
  FT_CHECK(EVP_DigestInit_ex(ctx_->md.get(), EVP_sha256(), nullptr) == 1);
}

Sha256::~Sha256() = default;

void Sha256::Update(const void* data, std::size_t n) {
  FT_CHECK(EVP_DigestUpdate(ctx_->md.get(), data, n) == 1);
}

std::string Sha256::HexDigest() {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  FT_CHECK(EVP_DigestFinal_ex(ctx_->md.get(), md, &len) == 1);
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out.push_back(kHex[md[i] >> 4]);
    out.push_back(kHex[md[i] & 15]);
  }
  return out;
}

std::string Sha256Hex(std::string_view bytes) {
  Sha256 h;
  h.Update(bytes.data(), bytes.size());
  return h.HexDigest();
}

std::string Sha256File(const std::filesystem::path& path) {
  RegularFile file(path);
  Sha256 h;
  std::vector<char> buf(1 << 16);
  while (const std::size_t n = file.Read(buf.data(), buf.size())) h.Update(buf.data(), n);
  return h.HexDigest();
}

void FileChecksums::Record(const std::filesystem::path& path, std::string sha256) {
  std::lock_guard<std::mutex> lock(mutex_);
  sha256_[path.lexically_normal().string()] = std::move(sha256);
}

std::string FileChecksums::Of(const std::filesystem::path& path) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = sha256_.find(path.lexically_normal().string());
    if (it != sha256_.end()) return it->second;
  }
  return Sha256File(path);
}

std::size_t FileChecksums::recorded() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sha256_.size();
}

}  // namespace ft

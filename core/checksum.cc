#include "core/checksum.h"

#include <openssl/evp.h>

#include <fstream>
#include <memory>
#include <vector>

#include "core/error.h"
#include "core/regular_file.h"

namespace ft {
namespace {

struct MdCtxDeleter {
  void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
};

class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new()) {
    FT_CHECK(ctx_ != nullptr);
    FT_CHECK(EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) == 1);
  }
  void Update(const void* data, std::size_t n) {
    FT_CHECK(EVP_DigestUpdate(ctx_.get(), data, n) == 1);
  }
  std::string HexDigest() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    FT_CHECK(EVP_DigestFinal_ex(ctx_.get(), md, &len) == 1);
    static const char* kHex = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < len; ++i) {
      out.push_back(kHex[md[i] >> 4]);
      out.push_back(kHex[md[i] & 15]);
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, MdCtxDeleter> ctx_;
};

}  // namespace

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

}  // namespace ft

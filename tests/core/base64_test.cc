// Base64: RFC 4648's test vectors both ways, every byte value round trip, and bad text refused.
#include "core/base64.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Base64, EncodesAndDecodesTheRfcVectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(Base64(plain), encoded) << plain;
    EXPECT_EQ(DecodeBase64(encoded), plain) << encoded;
  }
}

TEST(Base64, EveryByteValueRoundTrips) {
  std::string bytes;
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
  for (std::size_t n = 250; n <= 256; ++n) {
    const std::string part = bytes.substr(0, n);
    EXPECT_EQ(DecodeBase64(Base64(part)), part) << n;
  }
}

TEST(Base64, RefusesTextThatIsNotBase64) {
  EXPECT_THAT([] { DecodeBase64("Zm9", "a screenshot"); },
              ThrowsMessage<InputError>(HasSubstr("a screenshot: not base64")));
  EXPECT_THAT([] { DecodeBase64("Zm*v", "a screenshot"); },
              ThrowsMessage<InputError>(HasSubstr("a screenshot: not base64")));
}

}  // namespace
}  // namespace ft

// Byte counts in flags and messages: decimal and binary units, and the forms that are refused.
#include "core/byte_size.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ByteSizeTest, ParsesDecimalAndBinaryUnits) {
  EXPECT_EQ(ft::ParseByteSize("2000000000", "--max-memory"), 2000000000);
  EXPECT_EQ(ft::ParseByteSize("8G", "--max-memory"), 8000000000);
  EXPECT_EQ(ft::ParseByteSize("8GB", "--max-memory"), 8000000000);
  EXPECT_EQ(ft::ParseByteSize("8g", "--max-memory"), 8000000000);
  EXPECT_EQ(ft::ParseByteSize("1.5T", "--max-memory"), 1500000000000);
  EXPECT_EQ(ft::ParseByteSize("512MiB", "--max-memory"), 512LL << 20);
  EXPECT_EQ(ft::ParseByteSize("4Ki", "--max-memory"), 4096);
  EXPECT_EQ(ft::ParseByteSize("100kB", "--max-memory"), 100000);
}

TEST(ByteSizeTest, RefusesWhatIsNotASize) {
  for (const char* bad : {"", "G", "-1G", "8X", "8GG", "iB", "nan", "1e30T"}) {
    EXPECT_THAT([&] { ft::ParseByteSize(bad, "--max-memory"); },
                ThrowsMessage<ft::InputError>(HasSubstr("--max-memory: expected a size such as")))
        << bad;
  }
}

TEST(ByteSizeTest, FormatsWithDecimalUnits) {
  EXPECT_EQ(ft::FormatBytes(512), "512 B");
  EXPECT_EQ(ft::FormatBytes(3200), "3.2 kB");
  EXPECT_EQ(ft::FormatBytes(51539607552), "51.5 GB");
  EXPECT_EQ(ft::FormatBytes(200000000), "200 MB");
}

}  // namespace

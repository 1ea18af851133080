#include "core/npy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Header(const std::string& dict) {
  std::string h = dict;
  const std::size_t unpadded = 10 + h.size() + 1;
  h.append((64 - unpadded % 64) % 64, ' ');
  h.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(h.size() & 0xff));
  out.push_back(static_cast<char>(h.size() >> 8));
  return out + h;
}

TEST(NpyTest, EncodesTheExactNumpyHeader) {
  const float data[6] = {0, 1, 2, 3, 4, 5};
  const std::string bytes = EncodeNpy(DType::kFloat32, {2, 3}, data);
  // what numpy.save writes for np.arange(6, dtype='<f4').reshape(2, 3)
  const std::string expected =
      Header("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }");
  ASSERT_GE(bytes.size(), expected.size());
  EXPECT_EQ(bytes.substr(0, expected.size()), expected);
  EXPECT_EQ(expected.size() % 64, 0u);
  EXPECT_EQ(bytes.size(), expected.size() + sizeof data);
}

TEST(NpyTest, OneDimensionalShapeHasTrailingComma) {
  const std::uint8_t data[3] = {1, 2, 3};
  const std::string bytes = EncodeNpy(DType::kUInt8, {3}, data);
  EXPECT_THAT(bytes, HasSubstr("'descr': '|u1'"));
  EXPECT_THAT(bytes, HasSubstr("'shape': (3,)"));
}

TEST(NpyTest, RoundTripsEveryDType) {
  const test_support::TempDir tmp("npy_test");
  const std::filesystem::path& dir = tmp.path();
  {
    std::vector<float> v = {1.5f, -2.25f, 3e30f, 0.f};
    WriteNpy(dir / "f.npy", {2, 1, 2}, v);
    NpyArray a = ReadNpy(dir / "f.npy");
    EXPECT_EQ(a.dtype, DType::kFloat32);
    EXPECT_EQ(a.shape, (std::vector<std::int64_t>{2, 1, 2}));
    EXPECT_EQ(std::vector<float>(a.Data<float>(), a.Data<float>() + 4), v);
  }
  {
    const double v[2] = {1.0 / 3.0, -1e-300};
    WriteNpy(dir / "d.npy", DType::kFloat64, {2}, v);
    NpyArray a = ReadNpy(dir / "d.npy");
    EXPECT_EQ(a.Data<double>()[0], v[0]);
    EXPECT_EQ(a.Data<double>()[1], v[1]);
  }
  {
    const std::int32_t v[3] = {-7, 0, 2147483647};
    WriteNpy(dir / "i.npy", DType::kInt32, {3, 1}, v);
    NpyArray a = ReadNpy(dir / "i.npy");
    EXPECT_EQ(a.Data<std::int32_t>()[0], -7);
    EXPECT_EQ(a.Data<std::int32_t>()[2], 2147483647);
    EXPECT_THROW(a.Data<float>(), InputError);
  }
  {
    std::vector<std::uint8_t> v = {0, 255};
    WriteNpy(dir / "u.npy", {1, 2}, v);
    EXPECT_EQ(ReadNpy(dir / "u.npy").Data<std::uint8_t>()[1], 255);
  }
  {
    WriteNpy(dir / "empty.npy", DType::kFloat32, {0, 4}, nullptr);
    EXPECT_EQ(ReadNpy(dir / "empty.npy").NumElements(), 0);
  }
}

TEST(NpyTest, ReadsVersion2HeadersAndInt64) {
  std::string dict = "{'descr': '<i8', 'fortran_order': False, 'shape': (2,), }";
  dict.append(64 - (12 + dict.size() + 1) % 64, ' ');
  dict.push_back('\n');
  std::string bytes("\x93NUMPY\x02\x00", 8);
  const std::uint32_t len = static_cast<std::uint32_t>(dict.size());
  bytes.append(reinterpret_cast<const char*>(&len), 4);
  bytes += dict;
  const std::int64_t v[2] = {5, -6};
  bytes.append(reinterpret_cast<const char*>(v), sizeof v);
  NpyArray a = DecodeNpy(bytes, "v2.npy");
  EXPECT_EQ(a.dtype, DType::kInt64);
  EXPECT_EQ(a.Data<std::int64_t>()[1], -6);
}

struct BadCase {
  const char* id;
  std::string bytes;
  const char* message;
};

class NpyBadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(NpyBadInputTest, IsRejectedWithAClearMessage) {
  const BadCase& c = GetParam();
  EXPECT_THAT([&] { DecodeNpy(c.bytes, "bad.npy"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("bad.npy"), HasSubstr(c.message))));
}

std::string WithPayload(const std::string& header, std::size_t n) {
  return header + std::string(n, '\0');
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NpyBadInputTest,
    ::testing::Values(
        BadCase{"bad_magic", "NOTNPY....", "bad magic"}, BadCase{"empty", "", "bad magic"},
        BadCase{
            "truncated_payload",
            WithPayload(Header("{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }"), 15),
            "truncated"},
        BadCase{
            "too_long_payload",
            WithPayload(Header("{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }"), 17),
            "expected 16"},
        BadCase{"truncated_header", std::string("\x93NUMPY\x01\x00\xff\x00{'descr'", 18),
                "truncated header"},
        BadCase{"fortran",
                Header("{'descr': '<f4', 'fortran_order': True, 'shape': (1,), }") +
                    std::string(4, '\0'),
                "fortran_order"},
        BadCase{"big_endian", Header("{'descr': '>f4', 'fortran_order': False, 'shape': (1,), }"),
                "unsupported dtype"},
        BadCase{"object_dtype", Header("{'descr': '|O', 'fortran_order': False, 'shape': (1,), }"),
                "unsupported dtype"},
        BadCase{
            "absurd_shape",
            Header("{'descr': '<f4', 'fortran_order': False, 'shape': (100000000, 100000000), }"),
            "exceeds the limit"},
        BadCase{"negative_dim",
                Header("{'descr': '<f4', 'fortran_order': False, 'shape': (-1,), }"),
                "non-negative"},
        BadCase{"missing_shape", Header("{'descr': '<f4', 'fortran_order': False, }"), "lacks"},
        BadCase{"garbage_header", Header("not a dict"), "malformed header"},
        BadCase{"version9", std::string("\x93NUMPY\x09\x00\x00\x00", 10),
                "unsupported .npy version"},
        // 10^12 elements declared by a 128-byte file: refused from the header, nothing allocated
        BadCase{"declares_1e12_elements",
                Header("{'descr': '<f4', 'fortran_order': False, 'shape': (1000000, 1000000), }"),
                "exceeds the limit of 8589934592 elements"},
        // under the element limit but 16 GB of payload promised: the file's size decides
        BadCase{"declares_4e9_elements_in_a_tiny_file",
                Header("{'descr': '<f4', 'fortran_order': False, 'shape': (4000000000,), }") +
                    std::string(8, '\0'),
                "payload is 8 bytes, expected 16000000000"},
        // the header length field promises 4096 bytes; the file ends after 64
        BadCase{"header_longer_than_the_file",
                std::string("\x93NUMPY\x01\x00\x00\x10", 10) + std::string(54, ' '),
                "truncated header"},
        BadCase{"header_longer_than_the_file_v2",
                std::string("\x93NUMPY\x02\x00\xff\xff\xff\x7f", 12) + "{'descr'",
                "truncated header"},
        BadCase{"big_endian_float64",
                Header("{'descr': '>f8', 'fortran_order': False, 'shape': (2,), }") +
                    std::string(16, '\0'),
                "unsupported dtype '>f8' (expected float32, float64, uint8, int32 or int64, "
                "little-endian)"},
        BadCase{"fortran_order_2d",
                Header("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 3), }") +
                    std::string(24, '\0'),
                "fortran_order arrays are not supported (expected C order)"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.id); });

TEST(NpyTest, ATruncatedFileIsRefusedNamingIt) {
  const test_support::TempDir tmp("npy_cut");
  const std::filesystem::path path = tmp.path() / "cut.npy";
  const std::vector<float> values(1000, 1.0f);
  WriteNpy(path, {10, 100}, values);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 1);
  EXPECT_THAT([&] { ReadNpy(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(path.string()),
                                              HasSubstr("payload is 3999 bytes, expected 4000"))));
}

TEST(NpyTest, MissingFileIsAnIoErrorNamingIt) {
  EXPECT_THAT([] { ReadNpy("/nonexistent/x.npy"); },
              ThrowsMessage<IoError>(HasSubstr("/nonexistent/x.npy")));
}

}  // namespace
}  // namespace ft

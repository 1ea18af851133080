#include "core/json_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(JsonReaderTest, ReadsPresentFieldsAndKeepsDefaults) {
  const Json j = Json::parse(R"({"a": 2.5, "n": 3, "v": [1, 2, 3], "s": "x", "sub": {"b": true}})");
  JsonObjectReader r(j, "cfg.json");
  double a = 0, missing = 7;
  int n = 0;
  Eigen::Vector3d v;
  std::string s;
  r.Read("a", &a);
  r.Read("missing", &missing);
  r.Read("n", &n);
  r.Read("v", &v);
  r.Read("s", &s);
  JsonObjectReader sub = r.Child("sub");
  bool b = false;
  sub.Read("b", &b);
  sub.Finish();
  r.Finish();
  EXPECT_EQ(a, 2.5);
  EXPECT_EQ(missing, 7);
  EXPECT_EQ(n, 3);
  EXPECT_EQ(v, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s, "x");
  EXPECT_TRUE(b);
}

TEST(JsonReaderTest, UnknownKeyNamesFileFieldAndValidKeys) {
  const Json j = Json::parse(R"({"camera": {"focal": 35}})");
  JsonObjectReader r(j, "cfg.json");
  JsonObjectReader cam = r.Child("camera");
  double f = 0;
  cam.Read("focal_length_mm", &f);
  EXPECT_THAT([&] { cam.Finish(); }, ThrowsMessage<InputError>(AllOf(
                                         HasSubstr("cfg.json: camera.focal"),
                                         HasSubstr("unknown key"), HasSubstr("focal_length_mm"))));
}

TEST(JsonReaderTest, TypeErrorsNameTheExpectedType) {
  const Json j = Json::parse(R"({"n": 1.5, "v": [1, 2], "q": [2, 0, 0, 0]})");
  JsonObjectReader r(j, "cfg.json");
  int n = 0;
  Eigen::Vector3d v;
  Eigen::Quaterniond q;
  EXPECT_THAT([&] { r.Read("n", &n); },
              ThrowsMessage<InputError>(HasSubstr("cfg.json: n: expected an integer, got 1.5")));
  EXPECT_THAT([&] { r.Read("v", &v); },
              ThrowsMessage<InputError>(HasSubstr("expected an array of 3 numbers")));
  EXPECT_THAT([&] { r.Read("q", &q); }, ThrowsMessage<InputError>(HasSubstr("unit quaternion")));
}

}  // namespace
}  // namespace ft

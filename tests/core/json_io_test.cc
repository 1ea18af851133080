// Hostile JSON from outside: every case is refused with an ft::InputError naming the file.
#include "core/json_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace ft {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void ExpectRefused(const std::string& text, const std::string& why) {
  EXPECT_THAT(
      [&] { ParseJson(text, "in.json"); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("'in.json' is not valid JSON: "), HasSubstr(why))))
      << text.substr(0, 40);
  EXPECT_THAT([&] { ParseOrderedJson(text, "in.json"); },
              ThrowsMessage<InputError>(HasSubstr("'in.json' is not valid JSON: ")));
}

TEST(JsonIoTest, ParsesValidDocuments) {
  const Json j = ParseJson(R"({"a": [1, 2, {"b": null}], "c": {"a": 1}, "d": -1.5e300})", "x");
  EXPECT_EQ(j["a"][2].is_object(), true);
  EXPECT_EQ(j["c"]["a"], 1);  // the same key in another object is fine
  const OrderedJson o = ParseOrderedJson(R"({"z": 1, "a": 2})", "x");
  EXPECT_EQ(o.begin().key(), "z");
  const std::string nested(kMaxJsonDepth, '[');
  EXPECT_NO_THROW(ParseJson(nested + std::string(kMaxJsonDepth, ']'), "x"));
}

TEST(JsonIoTest, DeepNestingIsRefusedWithoutExhaustingTheStack) {
  ExpectRefused(std::string(100000, '[') + std::string(100000, ']'), "nested deeper than 256");
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  ExpectRefused(objects + "1" + std::string(100000, '}'), "nested deeper than 256");
  ExpectRefused(std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']'),
                "nested deeper");
}

TEST(JsonIoTest, DuplicateKeysAreRefused) {
  ExpectRefused(R"({"max_objects": 3, "max_objects": 4})",
                R"(the key "max_objects" appears twice)");
  ExpectRefused(R"({"a": {"b": 1, "b": 1}})", R"(the key "b" appears twice)");
}

TEST(JsonIoTest, NumbersAndLiteralsOutsideJsonAreRefused) {
  ExpectRefused(R"({"x": 1e999999})", "number overflow");
  ExpectRefused(R"({"x": NaN})", "syntax error");
  ExpectRefused(R"({"x": Infinity})", "syntax error");
  ExpectRefused(R"({"x": -Infinity})", "syntax error");
}

TEST(JsonIoTest, InvalidUtf8AndTruncationAreRefused) {
  ExpectRefused("{\"x\": \"\xff\xfe\"}", "ill-formed UTF-8");
  ExpectRefused(R"({"x": [1, 2)", "syntax error");
  ExpectRefused("", "syntax error");
}

}  // namespace
}  // namespace ft

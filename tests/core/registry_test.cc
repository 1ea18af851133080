#include "core/registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

namespace ft {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using Factory = std::function<int()>;

TEST(RegistryTest, SortsAndFindsByName) {
  Registry<Factory> r("widget", {{"zeta", "", [] { return 26; }}, {"alpha", "", [] { return 1; }}});
  EXPECT_EQ(r.entries().front().name, "alpha");
  EXPECT_EQ(r.Find("zeta").factory(), 26);
  EXPECT_TRUE(r.Contains("alpha"));
  EXPECT_FALSE(r.Contains("beta"));
}

TEST(RegistryTest, UnknownNameListsTheValidOnes) {
  Registry<Factory> r("widget", {{"b", "", [] { return 0; }}, {"a", "", [] { return 0; }}});
  EXPECT_THAT([&] { r.Find("c"); },
              ThrowsMessage<InputError>(HasSubstr("unknown widget 'c' (valid: a, b)")));
}

TEST(RegistryTest, DuplicatesAreABug) {
  EXPECT_THROW(
      Registry<Factory>("widget", {{"a", "", [] { return 0; }}, {"a", "", [] { return 1; }}}),
      InternalError);
}

}  // namespace
}  // namespace ft

#include "render/osmesa_context.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>

#include "core/error.h"

namespace ft::render {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(OsmesaContext, CreatesACoreProfileContextWithMsaa) {
  const auto ctx = OsmesaContext::Create();
  EXPECT_THAT(ctx->renderer(), HasSubstr("llvmpipe"));
  EXPECT_THAT(ctx->version(), HasSubstr("Core Profile"));
  EXPECT_GE(ctx->max_samples(), 4);
}

TEST(OsmesaContext, OnePerThread) {
  std::string renderers[2];
  std::thread threads[2];
  for (int i = 0; i < 2; ++i) {
    threads[i] = std::thread([&renderers, i] {
      auto ctx = OsmesaContext::Create();
      ctx->MakeCurrent();
      renderers[i] = ctx->renderer();
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(renderers[0], renderers[1]);
  EXPECT_FALSE(renderers[0].empty());
}

// A missing OSMesa is a clear run-time error, not a loader failure, before and after the real
// library was loaded.
TEST(OsmesaContext, MissingLibraryIsAClearError) {
  OsmesaOptions options;
  options.library = "libOSMesa-does-not-exist.so.8";
  EXPECT_THAT([&] { OsmesaContext::Create(options); },
              ThrowsMessage<Error>(AllOf(HasSubstr("render::OsmesaContext::Create()"),
                                         HasSubstr("libOSMesa-does-not-exist.so.8"),
                                         HasSubstr("apt-get install libosmesa6"))));
  const auto ctx = OsmesaContext::Create();  // the real one still loads afterwards
  EXPECT_THAT([&] { OsmesaContext::Create(options); },
              ThrowsMessage<Error>(HasSubstr("libOSMesa-does-not-exist.so.8")));
}

TEST(OsmesaContext, UnsupportedVersionIsAClearError) {
  OsmesaOptions options;
  options.gl_major = 9;
  EXPECT_THAT([&] { OsmesaContext::Create(options); },
              ThrowsMessage<Error>(AllOf(HasSubstr("render::OsmesaContext::Create()"),
                                         HasSubstr("OpenGL 9.3 core-profile"))));
}

}  // namespace
}  // namespace ft::render

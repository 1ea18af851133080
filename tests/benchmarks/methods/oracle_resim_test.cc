// The oracle: re-simulating the true initial state, the floor on the data's own engine.
#include "benchmarks/methods/oracle_resim.h"

#include <gtest/gtest.h>

#include "benchmarks/methods/method_registry.h"
#include "core/config.h"

namespace ft::benchmarks {
namespace {

TEST(OracleResim, IsPrivilegedAndTheFloorOnItsOwnEngine) {
#if !FT_WITH_BULLET
  GTEST_SKIP() << "built without Bullet";
#endif
  const ResolvedMethod m = ResolveMethod("oracle-resim:bullet", {});
  EXPECT_EQ(m.slug, "oracle-resim_bullet");
  EXPECT_TRUE(m.privileged());
  EXPECT_TRUE(m.inputs.scene);
  EXPECT_TRUE(m.is_floor("bullet"));
  EXPECT_FALSE(m.is_floor("ode"));
}

}  // namespace
}  // namespace ft::benchmarks

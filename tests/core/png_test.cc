#include "core/png.h"
#include <gtest/gtest.h>
TEST(Png, Placeholder) {}

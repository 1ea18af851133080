// The network's building blocks that need no training: the sampler's integrator.
#include "model/network.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ft::model {
namespace {

// dx/dt = x from x(0) = 1: x(1) = e. Euler with n steps gives (1 + 1/n)^n; Heun's method
// (every step but the last) gives (1 + h + h^2/2)^(n-1) (1 + h), h = 1/n.
TEST(IntegrateVelocityTest, EulerAndHeunTakeTheirExactSteps) {
  const auto velocity = [](const torch::Tensor& x, double) { return x; };
  const torch::Tensor one = torch::ones({1}, torch::kFloat64);
  for (int n : {1, 4, 10}) {
    const double h = 1.0 / n;
    EXPECT_NEAR(IntegrateVelocity(velocity, one, n, false).item<double>(), std::pow(1 + h, n),
                1e-12);
    EXPECT_NEAR(IntegrateVelocity(velocity, one, n, true).item<double>(),
                std::pow(1 + h + h * h / 2, n - 1) * (1 + h), 1e-12);
  }
  // Heun is the closer to e at the same step count
  EXPECT_LT(std::abs(IntegrateVelocity(velocity, one, 10, true).item<double>() - std::exp(1.0)),
            std::abs(IntegrateVelocity(velocity, one, 10, false).item<double>() - std::exp(1.0)));
  // the time argument is each step's start (and, for Heun, its end)
  const auto time = [](const torch::Tensor& x, double t) { return torch::full_like(x, t); };
  // x(1) = integral of t = 1/2: Euler sums left ends, 4 steps: (0 + 1/4 + 1/2 + 3/4) / 4
  EXPECT_NEAR(IntegrateVelocity(time, torch::zeros({1}, torch::kFloat64), 4, false).item<double>(),
              0.375, 1e-12);
  // Heun: trapezoids on the first 3 steps, a left end on the last: 9/32 + 3/16
  EXPECT_NEAR(IntegrateVelocity(time, torch::zeros({1}, torch::kFloat64), 4, true).item<double>(),
              9.0 / 32 + 3.0 / 16, 1e-12);
}

}  // namespace
}  // namespace ft::model

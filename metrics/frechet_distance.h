#pragma once
// Fréchet distance between two feature sets, each summarised by a Gaussian (mean and sample
// covariance), as in FID/FVD/FVMD:
//   FD = ||mu1 - mu2||^2 + tr S1 + tr S2 - 2 tr sqrtm((S1 + eps I)(S2 + eps I)),
// with eps = 1e-5 always added inside the square root (the traces use the un-offset S) and
// S the covariance with n - 1 normalisation. Units: squared feature units; 0 for identical
// sets, larger is worse. Everything is computed in double precision.
//
// tr sqrtm(AB) for symmetric positive definite A, B is the sum of the square roots of the
// eigenvalues of AB. With the Cholesky factor A = L L^T, L^T B L is similar to AB (and to
// A^1/2 B A^1/2) and symmetric, so its eigenvalues come from Eigen's SelfAdjointEigenSolver
// (values only); if A is numerically not positive definite the symmetric square root
// A^1/2 B A^1/2 from an eigendecomposition of A is used instead.
#include <Eigen/Core>
#include <cstdint>

namespace ft::metrics {

// Feature sets: one row per sample, one column per feature dimension.
using FeatureMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The regulariser added to both covariances inside tr sqrtm (the reference's default).
inline constexpr double kFrechetEps = 1e-5;

// First and second sample moments of a feature set of `count` samples in d dimensions.
struct FeatureMoments {
  std::int64_t count = 0;
  Eigen::VectorXd mean;     // [d]
  Eigen::MatrixXd scatter;  // [d, d] sum_i (x_i - mean)(x_i - mean)^T, symmetric

  // Sample covariance scatter / (count - 1); needs count >= 2.
  Eigen::MatrixXd Covariance() const;
};

// Moments of the rows of `features` (at least one row). Deterministic: the same input gives
// bit-identical output whatever the caller's threading.
FeatureMoments ComputeMoments(const FeatureMatrix& features);

// Pools `other` into `*into` as if both sample sets had been concatenated (Chan et al.'s
// pairwise update: no cancellation). `*into` may be empty (count 0). Dimensions must match.
void MergeMoments(const FeatureMoments& other, FeatureMoments* into);

// FD between two Gaussians given by means and covariances (symmetric positive semidefinite,
// same size d). `null_dims` counts extra dimensions, left out of mu/S, in which both
// distributions have zero variance and equal means: each adds sqrt(eps * eps) = eps to
// tr sqrtm (see FvmdCompactFeatures()). Throws ft::InputError on mismatched sizes.
double FrechetDistance(const Eigen::VectorXd& mu1, const Eigen::MatrixXd& sigma1,
                       const Eigen::VectorXd& mu2, const Eigen::MatrixXd& sigma2,
                       int null_dims = 0);

// FD between two sets given by their moments (each count >= 2).
double FrechetDistance(const FeatureMoments& a, const FeatureMoments& b, int null_dims = 0);

// FD between two sets of samples (rows; each at least 2 rows, same number of columns d).
// When the sets are small (n_a + n_b < d), both covariances live in the span of the
// m = n_a + n_b centred samples, and the distance is computed exactly in that m-dimensional
// span (Householder QR of the samples; the d - m directions outside it add eps each to
// tr sqrtm), which is much cheaper than the d x d route taken otherwise. `null_dims` as above.
double FrechetDistance(const FeatureMatrix& a, const FeatureMatrix& b, int null_dims = 0);

}  // namespace ft::metrics

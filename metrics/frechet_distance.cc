#include "metrics/frechet_distance.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace ft::metrics {
namespace {

// tr sqrtm(A B) for symmetric positive definite A and B: sum of sqrt(eigenvalues(L^T B L)).
double TraceSqrtProduct(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::Index d = a.rows();
  Eigen::MatrixXd m;
  Eigen::LLT<Eigen::MatrixXd> llt(a);
  if (llt.info() == Eigen::Success) {
    // similarity transform with the Cholesky factor: L^T B L
    const Eigen::MatrixXd l = llt.matrixL();
    const Eigen::MatrixXd bl = b * l.triangularView<Eigen::Lower>();
    m.noalias() = l.triangularView<Eigen::Lower>().transpose() * bl;
  } else {
    // fall back to the symmetric square root A^1/2 = V sqrt(max(lambda, 0)) V^T
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_a(a, Eigen::ComputeEigenvectors);
    const Eigen::VectorXd root = eig_a.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const Eigen::MatrixXd half =
        eig_a.eigenvectors() * root.asDiagonal() * eig_a.eigenvectors().transpose();
    m.noalias() = half * b * half;
  }
  // symmetrise away rounding so the solver sees an exactly symmetric matrix
  m = 0.5 * (m + m.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) {
    throw InternalError(
        "metrics::FrechetDistance(): eigensolver did not converge (d = " + std::to_string(d) + ")");
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < d; ++i) sum += std::sqrt(std::max(eig.eigenvalues()(i), 0.0));
  return sum;
}

}  // namespace

Eigen::MatrixXd FeatureMoments::Covariance() const {
  if (count < 2) {
    throw InputError("metrics::FeatureMoments::Covariance(): needs at least 2 samples, got " +
                     std::to_string(count));
  }
  return scatter / static_cast<double>(count - 1);
}

FeatureMoments ComputeMoments(const FeatureMatrix& features) {
  if (features.rows() < 1 || features.cols() < 1) {
    throw InputError("metrics::ComputeMoments(): empty feature matrix");
  }
  FeatureMoments m;
  m.count = features.rows();
  m.mean = features.colwise().sum().transpose() / static_cast<double>(features.rows());
  // centred scatter (two-pass: no cancellation), lower triangle by a rank update, mirrored
  const FeatureMatrix centred = features.rowwise() - m.mean.transpose();
  const Eigen::Index d = features.cols();
  m.scatter = Eigen::MatrixXd::Zero(d, d);
  m.scatter.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
  m.scatter.triangularView<Eigen::StrictlyUpper>() = m.scatter.transpose();
  return m;
}

void MergeMoments(const FeatureMoments& other, FeatureMoments* into) {
  if (other.count == 0) return;
  if (into->count == 0) {
    *into = other;
    return;
  }
  if (other.mean.size() != into->mean.size()) {
    throw InputError("metrics::MergeMoments(): dimensions differ");
  }
  const double na = static_cast<double>(into->count), nb = static_cast<double>(other.count);
  const double n = na + nb;
  const Eigen::VectorXd delta = other.mean - into->mean;
  into->mean += delta * (nb / n);
  into->scatter += other.scatter;
  into->scatter.noalias() += (na * nb / n) * (delta * delta.transpose());
  into->count += other.count;
}

double FrechetDistance(const Eigen::VectorXd& mu1, const Eigen::MatrixXd& sigma1,
                       const Eigen::VectorXd& mu2, const Eigen::MatrixXd& sigma2, int null_dims) {
  const Eigen::Index d = mu1.size();
  if (d == 0 || mu2.size() != d || sigma1.rows() != d || sigma1.cols() != d || sigma2.rows() != d ||
      sigma2.cols() != d || null_dims < 0) {
    throw InputError("metrics::FrechetDistance(): inconsistent sizes (d = " + std::to_string(d) +
                     ")");
  }
  const double mean_term = (mu1 - mu2).squaredNorm();
  const double trace_term = sigma1.trace() + sigma2.trace();
  // the eps offset is always added, in the square-root term only
  const Eigen::MatrixXd a = sigma1 + kFrechetEps * Eigen::MatrixXd::Identity(d, d);
  const Eigen::MatrixXd b = sigma2 + kFrechetEps * Eigen::MatrixXd::Identity(d, d);
  const double root_term = TraceSqrtProduct(a, b) + null_dims * kFrechetEps;
  return mean_term + trace_term - 2.0 * root_term;
}

double FrechetDistance(const FeatureMoments& a, const FeatureMoments& b, int null_dims) {
  return FrechetDistance(a.mean, a.Covariance(), b.mean, b.Covariance(), null_dims);
}

double FrechetDistance(const FeatureMatrix& a, const FeatureMatrix& b, int null_dims) {
  const Eigen::Index d = a.cols();
  if (b.cols() != d || a.rows() < 2 || b.rows() < 2 || null_dims < 0) {
    throw InputError("metrics::FrechetDistance(): feature sets of " + std::to_string(a.rows()) +
                     " x " + std::to_string(a.cols()) + " and " + std::to_string(b.rows()) + " x " +
                     std::to_string(b.cols()) + " (need >= 2 rows, equal columns)");
  }
  const Eigen::Index na = a.rows(), nb = b.rows(), m = na + nb;
  if (m >= d) return FrechetDistance(ComputeMoments(a), ComputeMoments(b), null_dims);

  // columns U = (x_i - mean)^T / sqrt(n - 1), so S = U U^T; [Ua Ub] = Q R with Q orthonormal
  const Eigen::VectorXd mean_a = a.colwise().mean().transpose();
  const Eigen::VectorXd mean_b = b.colwise().mean().transpose();
  Eigen::MatrixXd u(d, m);
  u.leftCols(na) = (a.rowwise() - mean_a.transpose()).transpose() / std::sqrt(na - 1.0);
  u.rightCols(nb) = (b.rowwise() - mean_b.transpose()).transpose() / std::sqrt(nb - 1.0);
  const double trace_term = u.squaredNorm();  // tr S_a + tr S_b
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(u);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();

  // in the span: S_a = Q Ra Ra^T Q^T; outside it both covariances are eps I
  const Eigen::MatrixXd eye = kFrechetEps * Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd sa = r.leftCols(na) * r.leftCols(na).transpose() + eye;
  const Eigen::MatrixXd sb = r.rightCols(nb) * r.rightCols(nb).transpose() + eye;
  const double root_term = TraceSqrtProduct(sa, sb) + (d - m + null_dims) * kFrechetEps;
  return (mean_a - mean_b).squaredNorm() + trace_term - 2.0 * root_term;
}

}  // namespace ft::metrics

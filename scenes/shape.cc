#include "scenes/shape.h"

#include <cmath>

#include "core/error.h"

namespace ft::scenes {

const char* ShapeName(Shape shape) {
  switch (shape) {
    case Shape::kCube:
      return "cube";
    case Shape::kCylinder:
      return "cylinder";
    case Shape::kSphere:
      return "sphere";
    case Shape::kMesh:
      return "mesh";
  }
  FT_CHECK(false);
}

const std::vector<Shape>& AllShapes() {
  static const std::vector<Shape> kAll = {Shape::kCube, Shape::kCylinder, Shape::kSphere};
  return kAll;
}

Shape ShapeFromName(const std::string& name) {
  if (name == ShapeName(Shape::kMesh)) return Shape::kMesh;
  std::string valid;
  for (Shape s : AllShapes()) {
    if (name == ShapeName(s)) return s;
    valid += (valid.empty() ? "" : ", ") + std::string(ShapeName(s));
  }
  valid += ", mesh";
  throw InputError("unknown shape '" + name + "' (valid: " + valid + ")");
}

double UnitVolume(Shape shape) {
  switch (shape) {
    case Shape::kCube:
      return 1.0;
    case Shape::kCylinder:
      return M_PI / 4.0;
    case Shape::kSphere:
      return M_PI / 6.0;
    case Shape::kMesh:
      break;
  }
  FT_CHECK(false);
}

Eigen::Vector3d PrincipalInertia(Shape shape, double scale, double mass) {
  const double a = scale;  // edge / diameter / height
  switch (shape) {
    case Shape::kCube: {
      const double i = mass * a * a / 6.0;
      return {i, i, i};
    }
    case Shape::kCylinder: {
      const double r = 0.5 * a, h = a;
      const double ixy = mass * (3.0 * r * r + h * h) / 12.0;
      return {ixy, ixy, 0.5 * mass * r * r};
    }
    case Shape::kSphere: {
      const double r = 0.5 * a;
      const double i = 0.4 * mass * r * r;
      return {i, i, i};
    }
    case Shape::kMesh:
      break;
  }
  FT_CHECK(false);
}

Eigen::Vector3d RotatedAabbHalfExtents(Shape shape, double scale,
                                       const Eigen::Quaterniond& rotation) {
  const Eigen::Matrix3d r = rotation.normalized().toRotationMatrix();
  const double h = 0.5 * scale;
  switch (shape) {
    case Shape::kCube:
      return r.cwiseAbs() * Eigen::Vector3d::Constant(h);
    case Shape::kCylinder: {
      // a disc of radius h with axis a spans h * sqrt(1 - a_i^2) along axis i; add the axis
      const Eigen::Vector3d axis = r.col(2);
      Eigen::Vector3d out;
      for (int i = 0; i < 3; ++i) {
        out[i] = h * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i])) + h * std::abs(axis[i]);
      }
      return out;
    }
    case Shape::kSphere:
      return Eigen::Vector3d::Constant(h);
    case Shape::kMesh:
      break;
  }
  FT_CHECK(false);
}

Eigen::Vector3d LocalSupport(Shape shape, double scale, const Eigen::Vector3d& dir) {
  const double h = 0.5 * scale;
  auto sign = [](double v) { return v >= 0 ? 1.0 : -1.0; };
  switch (shape) {
    case Shape::kCube:
      return {h * sign(dir.x()), h * sign(dir.y()), h * sign(dir.z())};
    case Shape::kCylinder: {
      const double rho = std::hypot(dir.x(), dir.y());
      Eigen::Vector3d p(0, 0, h * sign(dir.z()));
      if (rho > 0) {
        p.x() = h * dir.x() / rho;
        p.y() = h * dir.y() / rho;
      }
      return p;
    }
    case Shape::kSphere: {
      const double n = dir.norm();
      return n > 0 ? Eigen::Vector3d(h * dir / n) : Eigen::Vector3d(h, 0, 0);
    }
    case Shape::kMesh:
      break;
  }
  FT_CHECK(false);
}

}  // namespace ft::scenes

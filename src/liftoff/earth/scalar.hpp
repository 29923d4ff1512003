#pragma once
// Scalar types. Models are written once, templated on the scalar T, and run
// either on double (simulation) or on AutoDiff (exact derivatives for the optimizer).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <type_traits>

namespace liftoff {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
using Vec3d = Vec3<double>;

// Maximum number of decision variables differentiated in one pass. A fixed
// capacity keeps the derivative vectors on the stack (no heap allocation per operation).
inline constexpr int kMaxDerivatives = 48;
using DerivativeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDerivatives, 1>;
using AD = Eigen::AutoDiffScalar<DerivativeVector>;

// The double value of any scalar.
inline double value_of(double x) { return x; }
inline double value_of(const AD& x) { return x.value(); }

// A constant carrying an explicit zero derivative vector of size n. Eigen's AutoDiffScalar
// silently drops derivatives in `a += b` when a has none and b has some, so every AD
// quantity that is accumulated must start with the full derivative size.
template <class T>
inline T constant(double x, int n) {
  if constexpr (std::is_same_v<T, double>) return x;
  else return T(x, DerivativeVector::Zero(n));
}
inline int derivative_count(double) { return 0; }
inline int derivative_count(const AD& x) { return static_cast<int>(x.derivatives().size()); }

}  // namespace liftoff

namespace Eigen {
// Eigen's atan2 for AutoDiffScalar returns a heap-allocated derivative type; this exact
// overload (preferred to Eigen's template) keeps the derivatives on the stack.
inline liftoff::AD atan2(const liftoff::AD& y, const liftoff::AD& x) {
  const double yv = y.value(), xv = x.value();
  const double d = xv * xv + yv * yv;
  if (y.derivatives().size() == 0 && x.derivatives().size() == 0) return liftoff::AD(std::atan2(yv, xv));
  liftoff::DerivativeVector dy = y.derivatives(), dx = x.derivatives();
  if (dy.size() == 0) dy = liftoff::DerivativeVector::Zero(dx.size());
  if (dx.size() == 0) dx = liftoff::DerivativeVector::Zero(dy.size());
  return liftoff::AD(std::atan2(yv, xv), (xv * dy - yv * dx) / d);
}
// Cube root (Eigen has none for AutoDiffScalar): d cbrt(x) = dx / (3 cbrt(x)^2).
inline liftoff::AD cbrt(const liftoff::AD& x) {
  const double c = std::cbrt(x.value());
  return liftoff::AD(c, x.derivatives() / (3.0 * c * c));
}
// The same for the small fixed-size AD scalar of the height's preaccumulation (earth/frames.hpp).
inline AutoDiffScalar<Vector2d> cbrt(const AutoDiffScalar<Vector2d>& x) {
  const double c = std::cbrt(x.value());
  return AutoDiffScalar<Vector2d>(c, x.derivatives() / (3.0 * c * c));
}
}  // namespace Eigen

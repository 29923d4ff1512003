#pragma once
// Scalar types. Models are written once, templated on the scalar T, and run
// either on double (simulation) or on AutoDiff (exact derivatives for the optimizer).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>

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

// Scalar conversion of a double constant (works for double and AD).
template <class T>
inline T constant(double x) { return T(x); }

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
}  // namespace Eigen

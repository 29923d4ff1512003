#pragma once
// Drag coefficient against Mach number: linear interpolation, clamped at both ends.
// A table of one point is a constant drag coefficient.
#include <stdexcept>
#include <vector>

#include "liftoff/earth/scalar.hpp"

namespace liftoff::vehicle {

struct DragTable {
  std::vector<double> mach;  // strictly increasing [-]
  std::vector<double> cd;    // drag coefficient [-]

  static DragTable constant(double cd_value) { return DragTable{{0.0}, {cd_value}}; }

  template <class T>
  T cd_at(const T& mach_number) const {
    const double m = value_of(mach_number);
    if (mach.size() == 1 || m <= mach.front()) return T(cd.front());
    if (m >= mach.back()) return T(cd.back());
    // Few points (tens): a binary search keeps this cheap on the hot path.
    std::size_t lo = 0, hi = mach.size() - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (mach[mid] <= m ? lo : hi) = mid;
    }
    const double slope = (cd[hi] - cd[lo]) / (mach[hi] - mach[lo]);
    return cd[lo] + slope * (mach_number - mach[lo]);
  }
};

}  // namespace liftoff::vehicle

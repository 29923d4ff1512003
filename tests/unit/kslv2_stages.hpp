#pragma once
// KSLV-II's stages for the staging tests (Table 2 of the paper; structural fractions held at the
// exact ratios, reference README section 1): shared by the serial and the bounded P_S tests.
#include <vector>

#include "liftoff/staging/optimal_staging.hpp"

namespace liftoff::test {

inline std::vector<staging::StageSpec> kslv2_stages() {
  return {{"S1", 2923.0, 14900.0 / 143100.0}, {"S2", 3093.0, 5300.0 / 41900.0}, {"S3", 3188.0, 1800.0 / 12600.0}};
}

}  // namespace liftoff::test

#include "liftoff/design/coasts.hpp"

#include <algorithm>

namespace liftoff::design {

std::vector<int> restart_coasts(const Mission& m) {
  std::vector<int> out;
  const auto& ph = m.phases;
  for (std::size_t p = 1; p + 1 < ph.size(); ++p) {
    if (!ph[p].burning.empty() || ph[p - 1].burning.empty()) continue;
    auto next = std::find_if(ph.begin() + p + 1, ph.end(), [](const mission::Phase& q) { return !q.burning.empty(); });
    if (next == ph.end()) continue;
    const auto& before = ph[p - 1].burning;
    if (std::any_of(next->burning.begin(), next->burning.end(),
                    [&](int e) { return std::find(before.begin(), before.end(), e) != before.end(); }))
      out.push_back(int(p));
  }
  return out;
}

double coast_perigee_floor(const OrbitTarget& o) {
  if (o.perigee_altitude_m) return *o.perigee_altitude_m;
  if (o.altitude_m) return *o.altitude_m;
  return kCoastPerigeeFloor_m;
}

}  // namespace liftoff::design

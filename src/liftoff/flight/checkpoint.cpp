#include "liftoff/flight/checkpoint.hpp"

namespace liftoff::flight {

bool resumable(const FlightCheckpoint& c, const Mission& mission, const FlightInputs<double>& in) {
  const auto& k = c.inputs;
  if (!c.kept || c.mission != &mission || c.phase < 0 || in.steering.size() != k.steering.size() || std::size_t(c.phase) > k.steering.size())
    return false;
  for (int p = 0; p < c.phase; ++p)
    if (in.steering[p] != k.steering[p]) return false;
  return in.structural_mass_kg == k.structural_mass_kg && in.payload_mass_kg == k.payload_mass_kg &&
         in.duration_s == k.duration_s && in.throttle == k.throttle;
}

}  // namespace liftoff::flight

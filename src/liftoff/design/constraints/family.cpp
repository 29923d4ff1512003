#include "liftoff/design/constraints/family.hpp"

#include <algorithm>
#include <cmath>

namespace liftoff::design {

double ConstraintFamily::tolerance(const Constraint& c, const OrbitTarget&) const {
  double b = 0.0;
  if (std::isfinite(c.upper)) b = std::max(b, std::abs(c.upper));
  if (std::isfinite(c.lower)) b = std::max(b, std::abs(c.lower));
  return 1e-3 * b;
}

int separation_event(const flight::FlightResult<double>& flight, const std::string& object) {
  int ev = -1;
  for (std::size_t k = 0; k < flight.events.size(); ++k)
    if (flight.events[k].object == object) ev = int(k);
  return ev;
}

}  // namespace liftoff::design

#pragma once
// The Earth as the simulation sees it: shape, gravity and rotation constants.
// Every constant is settable from the mission file because benchmark problems
// from the literature are defined with their own constants.
#include "liftoff/earth/constants.hpp"

namespace liftoff::earth {

struct EarthModel {
  double equatorial_radius_m = constants::wgs84_a_m;   // a [m]
  double flattening = 1.0 / constants::wgs84_inv_flattening;  // f [-], 0 for a sphere
  double gm_m3_s2 = constants::wgs84_gm_m3_s2;          // GM [m^3/s^2]
  double rotation_rad_s = constants::earth_rotation_rad_s;  // omega_E [rad/s]
  double j2 = constants::earth_j2;                      // J2 [-], 0 for central gravity only

  double eccentricity_squared() const { return flattening * (2.0 - flattening); }
  double polar_radius_m() const { return equatorial_radius_m * (1.0 - flattening); }

  static EarthModel wgs84() { return {}; }
  // Sphere of the WGS84 equatorial radius, WGS84 GM and rotation, central gravity.
  static EarthModel sphere() {
    EarthModel e;
    e.flattening = 0.0;
    e.j2 = 0.0;
    return e;
  }
};

}  // namespace liftoff::earth

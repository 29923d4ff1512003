#pragma once
// A sensible start when the mission file gives only the number of steering nodes.
namespace liftoff {
struct Mission;
}

namespace liftoff::design {

struct LaunchAzimuth {
  double inertial_rad;  // of the inertial velocity at insertion
  double relative_rad;  // of the velocity relative to the rotating Earth at lift-off
};

// Azimuth for a target inclination from the launch latitude: sin A = cos i / cos(lat),
// corrected for the Earth's rotation with the circular speed at the target altitude.
LaunchAzimuth launch_azimuth(const Mission& mission);

// Fills the pitch/yaw nodes left as NaN by the loader: a pitch-over to 87 deg along
// the relative launch azimuth, then a linear pitch programme from 25 deg down to 0 at
// insertion along the inertial azimuth.
void fill_initial_steering(Mission& mission);

}  // namespace liftoff::design

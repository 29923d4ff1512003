#pragma once
// Output generation (paper sec. III.B, Table 1): the flight status, IIP and orbital
// elements of one sample of the flight, in the units of the result files.
#include <optional>
#include <string>

#include "liftoff/flight/records.hpp"
#include "liftoff/outputs/impact_point.hpp"
#include "liftoff/outputs/orbital_elements.hpp"

namespace liftoff {
struct Mission;
}

namespace liftoff::outputs {

struct FlightStatus {
  double time_s = 0.0;
  int phase = 0;
  double altitude_m = 0.0;                 // geodetic
  double latitude_rad = 0.0;               // geodetic
  double longitude_rad = 0.0;
  double inertial_speed_m_s = 0.0;
  double relative_speed_m_s = 0.0;         // relative to the rotating Earth
  double dynamic_pressure_Pa = 0.0;
  double mach = 0.0;
  double flight_path_angle_rad = 0.0;      // inertial velocity above the local horizontal
  double relative_flight_path_angle_rad = 0.0;
  double azimuth_rad = 0.0;                // heading of the relative velocity, from north
  double alpha_rad = 0.0;                  // angle of attack (pitch plane)
  double sideslip_rad = 0.0;
  double pitch_rad = 0.0, yaw_rad = 0.0;   // commanded thrust attitude
  double thrust_N = 0.0, drag_N = 0.0, mass_kg = 0.0, axial_acceleration_m_s2 = 0.0;
  flight::Losses<double> losses;
  std::optional<ImpactPoint<double>> iip;  // none while in orbit
  OrbitalElements<double> elements;
  Vec3d r_eci, v_eci;
};

FlightStatus flight_status(const flight::StepSample<double>& s, const Mission& mission);

// The IIP used for reporting and for the optimizer's constraints: analytic, to the
// ellipsoid surface under the impact point (geodetic latitude).
template <class T>
std::optional<ImpactPoint<T>> impact_point_of(const Vec3<T>& r_eci, const Vec3<T>& v_eci,
                                              const T& time_s, const earth::EarthModel& earth) {
  return analytic_iip_ellipsoid(r_eci, v_eci, time_s, earth);
}

}  // namespace liftoff::outputs

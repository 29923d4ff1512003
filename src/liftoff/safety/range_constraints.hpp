#pragma once
// Range-safety constraint functions for the NLP and the re-flight check (docs/range-safety.md).
//
// For the lead wiring them into design/ (one row per object for drop zones, one row per
// integration sample of the selected phases for each keep-out zone), every function here is a
// template on the scalar (double, or liftoff::AD for exact derivatives) and returns a MARGIN
// [rad of arc on the unit sphere; times earth.equatorial_radius_m: metres] that must be >= 0:
//   drop zone : zone_margin_rad(iip, zone)            >= 0   (row bounds [0, inf))
//   keep-out  : keep_out_margin_rad(iip, k, R)          >= 0   (row bounds [0, inf))
//   keep-out at a sample: corridor_margin_rad(r, v, t, k, earth) >= 0 (IIP of that state)
// Scale the rows by kDeg (as the IIP rows are) to keep them of order one.
#include <optional>
#include <string>
#include <vector>

#include "liftoff/earth/earth_model.hpp"
#include "liftoff/flight/records.hpp"
#include "liftoff/outputs/flight_status.hpp"
#include "liftoff/outputs/impact_point.hpp"
#include "liftoff/safety/safety_spec.hpp"

namespace liftoff {
struct Mission;
}

namespace liftoff::safety {

// Value of a row whose IIP does not exist (the object or vehicle would orbit): a drop-zone
// row reads violated (-1 rad, about -6400 km), a keep-out row satisfied (+1 rad): an orbiting
// vehicle falls nowhere.
inline constexpr double kNoImpactZoneMargin_rad = -1.0;
inline constexpr double kNoImpactKeepOutMargin_rad = 1.0;

// How far the impact point lies inside the drop zone [rad]; < 0: outside.
template <class T>
T zone_margin_rad(const outputs::ImpactPoint<T>& iip, const Zone& zone) {
  return signed_distance_rad(zone, iip.latitude_rad, iip.longitude_rad);
}

// How far the impact point lies outside the keep-out zone, beyond its margin [rad]; < 0: in it.
template <class T>
T keep_out_margin_rad(const outputs::ImpactPoint<T>& iip, const KeepOut& k, double radius_m) {
  return -signed_distance_rad(k.zone, iip.latitude_rad, iip.longitude_rad) - k.margin_m / radius_m;
}

// Keep-out margin of the IIP of one state (an integration sample: r_eci, v_eci, time since
// lift-off), with the IIP the optimizer uses for the separation constraints
// (outputs::impact_point_of). The corridor of a phase is this row at each of its samples.
template <class T>
T corridor_margin_rad(const Vec3<T>& r_eci, const Vec3<T>& v_eci, const T& time_s, const KeepOut& k,
                      const earth::EarthModel& earth) {
  const auto iip = outputs::impact_point_of(r_eci, v_eci, time_s, earth);
  if (!iip) return T(kNoImpactKeepOutMargin_rad) + 0.0 * time_s;  // keeps the derivative size
  return keep_out_margin_rad(*iip, k, earth.equatorial_radius_m);
}

// Whether keep-out zone k applies to samples of this phase.
inline bool applies_to(const KeepOut& k, int phase) {
  for (int p : k.phases)
    if (p == phase) return true;
  return false;
}

// One row of a re-flight check.
struct MarginRecord {
  std::string what;           // "drop zone of stage1", "keep-out land"
  double margin_m = 0.0;      // smallest margin found [m]; < 0: violated
  double time_s = 0.0;        // where it was smallest (separation time, or the sample's time)
  double latitude_deg = 0.0, longitude_deg = 0.0;  // the IIP there
  int samples_checked = 0;
  int samples_violating = 0;
  bool holds = true;
};

// Drop zones at the separations of `flight` (one record per zone), and keep-out zones along
// its samples (one record per zone: the smallest margin over every sample of its phases).
// Meant for the dense re-flight (design/optimize.cpp's `reflown`), as the q limit is checked.
// `tolerance_m` is allowed below zero (nodes of the optimizer vs dense samples).
std::vector<MarginRecord> check_range_safety(const flight::FlightResult<double>& flight, const Mission& mission,
                                             const SafetySpec& safety, double tolerance_m = 0.0);

}  // namespace liftoff::safety

#pragma once
// Where a flight turns its orbit plane (issue 31: dog-legs and plane changes). Per phase: the angle
// between the orbit normals h = r x v at its start and end, the inclinations, and what the thrust
// spent out of the instantaneous orbit plane. With beta the angle of the thrust out of that plane
// (sin beta = d . h / |h|, d the thrust direction) and a = T / m:
//   out-of-plane delta-v  = int a |sin beta| dt  (what turns the plane),
//   plane-change cost     = int a (1 - cos beta) dt  (the in-plane delta-v given up for it, the
//                            price in the units of the textbook's impulsive plane change).
// The shares divide each phase's cost by the flight's. Trapezoids over the flight's samples.
// docs/result-json.md, "plane_change".
#include <string>
#include <vector>

#include "liftoff/flight/records.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::outputs {

struct PhasePlaneChange {
  std::string phase;
  double plane_change_rad = 0.0;            // angle between the orbit normals at the phase's start and end
  double inclination_start_rad = 0.0, inclination_end_rad = 0.0;
  double out_of_plane_delta_v_m_s = 0.0;    // int a |sin beta| dt
  double cost_m_s = 0.0;                    // int a (1 - cos beta) dt
  double cost_share = 0.0;                  // cost / the flight's cost (0 when the flight's is 0)
};

struct PlaneChangeReport {
  std::vector<PhasePlaneChange> phases;
  double launch_geocentric_latitude_rad = 0.0;
  // The plane change the orbit needs beyond the planes the pad reaches directly (inclinations in
  // [latitude, 180 deg - latitude]): latitude - i below, i - (180 deg - latitude) above, else 0.
  double needed_rad = 0.0;
  double cost_m_s = 0.0;                    // the sum over the phases
  // Textbook impulsive plane change of needed_rad at the final orbit's apogee, 2 v_a sin(di / 2)
  // (Vallado, Fundamentals of Astrodynamics, inclination-only change; Curtis, Orbital Mechanics, plane change); null
  // (NaN) for an orbit with no apogee.
  double textbook_apogee_delta_v_m_s = 0.0;
};

// The geocentric latitude of a geodetic one (the orbit plane passes through the Earth's centre).
double geocentric_latitude(double geodetic_rad, const earth::EarthModel& earth);

// The plane change an inclination needs beyond those the pad reaches directly [rad, >= 0].
double plane_change_needed(double inclination_rad, double geocentric_latitude_rad);

PlaneChangeReport plane_change_report(const flight::FlightResult<double>& fr, const Mission& m);

}  // namespace liftoff::outputs

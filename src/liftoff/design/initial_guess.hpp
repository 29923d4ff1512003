#pragma once
// A first guess that flies, built from the vehicle and the orbit when the mission file gives
// only the number of steering nodes (`{nodes: n}`). The rule is documented in docs/first-guess.md.
#include <string>

#include "liftoff/design/posed_mission.hpp"

namespace liftoff::design {

struct LaunchAzimuth {
  double inertial_rad;  // of the inertial velocity at insertion
  double relative_rad;  // of the velocity relative to the rotating Earth at lift-off
};

// Azimuth for a target inclination from the launch latitude: sin A = cos i / cos(lat),
// corrected for the Earth's rotation with the circular speed at the target altitude.
LaunchAzimuth launch_azimuth(const PosedMission& mission);

// What the guess chose (for the log and the diagnosis).
struct FirstGuess {
  bool filled = false;                     // some nodes were left to the guess
  bool searched = false;                   // the searches ran (else the fixed fallback rule)
  double pitch_over_end_rad = 0.0;         // pitch at the end of the pitch-over
  double turn_end_aim_rad = 0.0;           // the aim that stood (kTurnEndFlightPathAimsDeg)
  double turn_end_flight_path_rad = 0.0;   // inertial flight-path angle when the upper stages take over
  double upper_initial_pitch_rad = 0.0;    // theta_0 of the linear-tangent law tan(theta) = tan(theta_0) (1 - tau)
  double upper_final_pitch_rad = 0.0;      // theta_f, the pitch at the end of the flight
  double final_altitude_m = 0.0;           // of the guessed flight (target: the orbit's altitude)
  double target_altitude_m = 0.0;
  std::string note;                        // why a search fell back, empty when both converged
};

// Inertial flight-path angles aimed at when the gravity turn hands over to the steered upper stages,
// in the order tried: the first for which the upper-stage law reaches the target altitude stands.
inline constexpr double kTurnEndFlightPathAimsDeg[] = {30.0, 25.0, 20.0, 15.0, 10.0, 5.0};

// Fills the pitch/yaw nodes left as NaN by the loader:
//  1. pitch-over phases (steered phases before the first gravity turn) go linearly from the
//     vertical to theta_k along the relative launch azimuth; theta_k is found by bisection on the
//     flight up to the hand-over so that the inertial flight-path angle there is
//     the first of kTurnEndFlightPathAimsDeg that lets step 2 succeed (a flight that hits the ground counts as too flat);
//  2. steered phases after it follow tan(theta) = tan(theta_0) (1 - tau), tau the fraction of the
//     time from the hand-over to the end of the flight, along the inertial azimuth; theta_0 is
//     found by bisection so that the guessed flight ends at the target altitude.
// Either search falls back to the fixed rule (87 deg; 25 deg -> 0) when it cannot bracket.
FirstGuess fill_initial_steering(PosedMission& mission);

}  // namespace liftoff::design

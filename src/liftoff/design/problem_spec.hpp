#pragma once
// What the optimizer is asked (paper problem P_I, eqs. 21-28), as declared in the
// mission file, with its range-safety part. The NLP itself is built from this by
// design/launch_problem; design/posed_mission pairs it with the Mission it is about.
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "liftoff/design/registry.hpp"
#include "liftoff/outputs/engineering_checks.hpp"
#include "liftoff/safety/safety_spec.hpp"
#include "liftoff/earth/constants.hpp"

namespace liftoff::design {

struct Bound {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool is_set() const { return std::isfinite(lower) || std::isfinite(upper); }
};

// Orbit insertion (eq. 24) and more general element constraints, at the end of the last phase.
// Angles that are undefined for the target (RAAN of an equatorial orbit, argument of
// perigee of a circular one) are refused by the loader.
struct OrbitTarget {
  std::optional<double> altitude_m;              // geodetic altitude at insertion [m]
  std::optional<double> flight_path_angle_rad;   // inertial [rad]
  std::optional<double> inertial_speed_m_s;      // [m/s]
  bool circular_speed = false;                   // |v| = sqrt(GM/|r|)
  std::optional<double> inclination_rad;         // [rad]
  std::optional<double> semi_major_axis_m;
  std::optional<double> eccentricity;
  std::optional<double> raan_rad;
  std::optional<double> argument_of_perigee_rad;
  std::optional<double> perigee_altitude_m;      // above the equatorial radius [m]
  std::optional<double> apogee_altitude_m;       // above the equatorial radius [m]
  // Acceptance tolerances used when reporting "satisfied" (the solver drives them to ~0).
  double altitude_tolerance_m = 100.0;
  double angle_tolerance_rad = 0.01 * constants::pi / 180.0;
  double speed_tolerance_m_s = 1.0;
};

// Eqs. 27-28: bounds on the IIP of a separated object, at its separation.
struct ImpactConstraint {
  std::string object;    // an element name or the fairing's name
  Bound latitude_rad;    // geodetic [rad]
  Bound longitude_rad;   // [rad]
};

struct ProblemSpec {
  bool present = false;
  Objective objective = Objective::min_liftoff_mass;
  std::vector<std::string> sized_elements;    // elements whose structural mass is a variable
  double structural_mass_min_factor = 0.3;    // bounds relative to the initial guess
  double structural_mass_max_factor = 3.0;
  double pitch_min_rad = -10.0 * constants::pi / 180.0;
  double pitch_max_rad = 90.0 * constants::pi / 180.0;
  double yaw_range_rad = 60.0 * constants::pi / 180.0;  // +- around the initial guess
  double payload_min_factor = 0.01;           // max_payload: lower bound on payload / initial
  double payload_max_factor = 3.0;            // max_payload: upper bound on payload / initial
  double duration_min_factor = 0.05;          // free phases: duration bounds / initial guess
  double duration_max_factor = 3.0;
  // Default: multiple shooting, the more robust at equal optima (docs/validation.md); a mission
  // with a `hold` phase falls back to single shooting unless the file names a transcription.
  Transcription transcription = Transcription::multiple_shooting;
  bool transcription_given = false;
  // A gravity turn starts at zero angle of attack: the phase before it must end with its thrust
  // along the air-relative velocity, else the attitude steps there (issue 11). The paper's
  // formulation lets it step (`gravity_turn_start: free`, stated in the paper's case files).
  bool align_gravity_turn_start = true;
  bool align_gravity_turn_start_given = false;  // stated in the file (else a warning: the default changed)
  // What design/phrasing.hpp rewrote, and warnings of defaults the file relies on (result.json, terminal).
  std::vector<std::string> phrasing_notes;
  double segment_max_s = 30.0;                // multiple shooting: longest segment of an unsteered phase [s]
  int threads = 0;                            // multiple shooting: threads flying the segments, 0 = the machine's cores (optimize.threads, --threads)
  std::map<std::string, std::string> ipopt_options;  // passed through (optimize.ipopt)
  OrbitTarget orbit;
  std::optional<double> max_dynamic_pressure_Pa;     // eq. 26
  std::optional<double> max_q_alpha_Pa_rad;          // structural load
  std::optional<double> max_axial_acceleration_m_s2;
  std::optional<double> max_attitude_rate_rad_s;     // issue 11: between consecutive powered samples
  std::optional<double> max_fairing_heat_flux_W_m2;  // issue 11: 0.5 rho v^3 at fairing jettison
  std::vector<ImpactConstraint> impacts;
  bool launch_southward = false;               // initial-guess azimuth: the southbound solution
  Solver solver = Solver::ipopt;
  int max_iterations = 300;
  double tolerance = 1e-7;
  safety::SafetySpec safety;  // drop-zone polygons, IIP keep-out zones, dispersions (io/zones_file)

  // The path limits the file declares, for the engineering checks of a flight.
  outputs::DeclaredLimits declared_limits() const {
    return {max_dynamic_pressure_Pa, max_q_alpha_Pa_rad, max_axial_acceleration_m_s2, max_attitude_rate_rad_s,
            max_fairing_heat_flux_W_m2};
  }
};

}  // namespace liftoff::design

#pragma once
// Multiple shooting: start states for the segments a first guess does not reach (it hit the
// ground or ended early). Rule (docs/architecture.md, "A guess need not fly"): from the last
// start state the guess did reach, (r_a, v_a) at t_a, towards the target orbit at the guess's
// final time t_f, in the plane of r_a and v_a; with f = (t - t_a) / (t_f - t_a):
//   radius     R(f) = |r_a| + (R_T - |r_a|) (2f - f^2)      (climb rate falls linearly to 0)
//   horizontal speed  v_h(f) = v_h,a + f (v_T - v_h,a)
//   radial speed      v_r(f) = 2 (1 - f) (R_T - |r_a|) / (t_f - t_a)
//   downrange angle   from the mean horizontal speed over the mean radius.
// R_T and v_T come from the orbit target (altitude, perigee/apogee or semi-major axis; circular
// speed, vis-viva or the given inertial speed), else 200 km above r_a at circular speed.
#include <Eigen/Core>

#include <vector>

#include "liftoff/design/problem_spec.hpp"

namespace liftoff {
struct Mission;
}

namespace liftoff::design {

using StartState = Eigen::Matrix<double, 6, 1>;  // r_eci [m], v_eci [m/s]

// Fills starts[reached..] given starts[anchor] (anchor < reached) and the segment start times.
void fill_unreached_starts(const Mission& mission, const OrbitTarget& orbit, const std::vector<double>& start_times_s, double final_time_s,
                           int anchor, std::vector<StartState>& starts);

}  // namespace liftoff::design

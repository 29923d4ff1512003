// Loads a mission file (Case I: cases/kslv2-case1.yaml), solves its optimize section with
// IPOPT and prints the status, the lift-off mass and the final orbit. Exit 0 when optimal.
#include <cstdio>
#include <exception>

#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/outcome_json.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MISSION.yaml\n", argv[0]);
    return 2;
  }
  try {
    const liftoff::io::MissionFile mission = liftoff::io::load_mission(argv[1]);
    liftoff::design::LaunchProblem problem(mission);
    liftoff::design::SolverOptions options;
    options.max_iterations = mission.problem.max_iterations;
    options.tolerance = mission.problem.tolerance;
    options.verbose = false;
    const auto outcome = liftoff::design::optimize(problem, "ipopt", options);
    const auto result = liftoff::io::outcome_json(problem, outcome);
    std::printf("status %s\nliftoff_mass_kg %.1f\nperigee_altitude_km %.3f\n", outcome.status.c_str(),
                result.at("liftoff_mass_kg").get<double>(),
                result.at("final_orbit").at("perigee_altitude_m").get<double>() / 1000.0);
    return outcome.status == "optimal" ? 0 : 1;
  } catch (const liftoff::io::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

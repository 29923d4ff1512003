#pragma once
// One point of a sweep: its mission (the file with the swept keys set) and its solve,
// warm-started from a neighbour's optimum and retried from the default guess if that fails.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "liftoff/io/mission_file.hpp"
#include "liftoff/trade/grid.hpp"

namespace liftoff::trade {

// The mission file `root` with each axis' key set to `values`; validated like a file
// (throws io::InputError, naming the file and the assignments).
io::MissionFile mission_with(const YAML::Node& root, const std::string& file, const std::vector<SweepAxis>& axes,
                     const std::vector<double>& values);

struct PointOptions {
  std::optional<design::Solver> solver;  // none: the mission's
  int max_iterations = 0;  // 0: the mission's
};

struct PointResult {
  std::string status = "failed";  // the outcome's (design/status.hpp), or kNotSolved (trade/sweep.hpp)
  std::string start;              // "default guess", "neighbour", "default guess (neighbour failed)"
  long warm_from = -1;            // the point whose optimum was the start (-1: default guess)
  nlohmann::json result;          // result.json, with sensitivities (null if no solve ran)
  std::string trajectory_csv;
  Eigen::VectorXd x;              // the optimum (scaled variables), for the neighbours
  int iterations = 0;             // of the attempt kept
  int total_iterations = 0;       // of every attempt
  double wall_time_s = 0.0;       // of every attempt (the only figure that varies run to run)
  std::string diagnosis;          // why it is not optimal (empty when optimal)
};

// Solves one mission; `warm` (may be null) is a neighbour's optimum, used when it has the
// same number of variables.
PointResult solve_point(const io::MissionFile& mission, const Eigen::VectorXd* warm, const PointOptions& options);

}  // namespace liftoff::trade

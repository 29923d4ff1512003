// Tables printed on demand for the docs (issue 25: moved out of the unit-test binary, where they asserted
// nothing). Each survey solves Case I many times; none is part of ctest.
//   build/bench/liftoff_surveys case1-payload-sweep                 docs/launchers.md, "payload sweep"
//   build/bench/liftoff_surveys case1-perturbed-starts              docs/launchers.md, "perturbed starts"
//   build/bench/liftoff_surveys multiple-shooting-perturbed-starts  docs/validation.md, both transcriptions
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "liftoff/design/continuation.hpp"
#include "liftoff/design/diagnosis.hpp"
#include "liftoff/design/launch_problem.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/earth/constants.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {

std::string source(const std::string& rel) { return std::string(LIFTOFF_SOURCE_DIR) + "/" + rel; }
std::string case_path(const char* name) { return source(std::string("cases/") + name); }

io::MissionFile case1_with_payload(double payload_kg) {
  std::ifstream f(source("cases/kslv2-case1.yaml"));
  std::stringstream t;
  t << f.rdbuf();
  std::string s = t.str();
  const std::string key = "payload_mass_kg: 3000";
  s.replace(s.find(key), key.size(), "payload_mass_kg: " + std::to_string(payload_kg));
  return io::parse_mission(s, "case1-payload.yaml");
}

design::SolverOptions quiet() {
  design::SolverOptions so;
  so.verbose = false;
  return so;
}

// Case I from 1,000 to 5,000 kg of payload: first solve, continuation, diagnosis (docs/launchers.md).
void case1_payload_sweep() {
  std::printf("| payload [kg] | first solve | iterations | time [s] | continuation | final status | iterations (all steps) | time (all) [s] | lift-off mass [kg] | diagnosis |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (double pl = 1000; pl <= 5000; pl += 250) {
    const io::MissionFile m = case1_with_payload(pl);
    const auto t0 = std::chrono::steady_clock::now();
    const auto c = design::solve_with_continuation(m, design::Solver::ipopt, quiet());
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int it = 0;
    for (const auto& s : c.steps) it += s.iterations;
    std::string why;
    if (c.outcome.status != "optimal" && c.outcome.status != "acceptable") {
      const auto d = design::diagnose(*c.problem, c.outcome, design::Solver::ipopt, quiet(), !c.continued);
      for (std::size_t i = 0; i < d.findings.size() && i < 2; ++i) why += d.findings[i] + "; ";
      if (c.continued && c.steps.size() > 1) why = fmt::format("fixed vehicle carries {:.0f} kg; ", c.steps[1].payload_kg) + why;
    } else {
      const auto b = design::bounds_holding(*c.problem, c.outcome);
      for (const auto& x : b)
        if (x.variable.rfind("m_s", 0) == 0) why += x.variable + " on its " + x.side + " bound; ";
    }
    std::printf("| %.0f | %s | %d | %.2f | %s | %s | %d | %.2f | %.1f | %s |\n", pl, c.steps[0].status.c_str(), c.steps[0].iterations,
                c.steps[0].wall_time_s, c.continued ? "yes" : "no", c.outcome.status.c_str(), it, t,
                c.outcome.flight.ok() ? c.outcome.flight.liftoff_mass_kg : 0.0, why.c_str());
    std::fflush(stdout);
  }
}

// 20 perturbed Case I starts from the program's first guess (docs/launchers.md).
void case1_perturbed_starts() {
  const io::MissionFile m = io::load_mission(source("cases/kslv2-case1.yaml"));
  design::LaunchProblem base(m);
  const auto ref = design::optimize(base, design::Solver::ipopt, quiet());
  const double m_ref = ref.flight.liftoff_mass_kg;
  std::mt19937 gen(20261216u);
  std::uniform_real_distribution<double> mass(0.85, 1.15), angle(-5.0, 5.0);
  int close = 0, accepted = 0;
  std::printf("| start | fraction of the perturbation kept (flying_start) | status | iterations | time [s] | lift-off mass [kg] | vs reference |\n|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < 20; ++k) {
    design::LaunchProblem p(m);
    Eigen::VectorXd x = p.initial_point();
    for (int i = 0; i < p.num_variables(); ++i) {
      const auto kind = p.variables()[i].kind;
      if (kind == design::VariableKind::structural_mass) x(i) *= mass(gen);
      else if (kind == design::VariableKind::steering) x(i) += angle(gen) * constants::deg;
    }
    const double kept = design::flying_start(p, x);
    std::string status;
    double mass_kg = 0, t = 0;
    int it = 0;
    try {
      const auto o = design::optimize(p, design::Solver::ipopt, quiet());
      status = o.status, mass_kg = o.flight.ok() ? o.flight.liftoff_mass_kg : 0.0, t = o.wall_time_s, it = o.solve.iterations;
    } catch (const std::exception& e) {
      status = std::string("refused: ") + e.what();
    }
    const double rel = mass_kg / m_ref - 1.0;
    accepted += status == "optimal" || status == "acceptable";
    close += (status == "optimal" || status == "acceptable") && std::abs(rel) < 1e-3;
    std::printf("| %d | %.3f | %s | %d | %.2f | %.1f | %+.4f %% |\n", k + 1, kept, status.c_str(), it, t, mass_kg, 100 * rel);
    std::fflush(stdout);
  }
  std::printf("reference %.1f kg; accepted %d / 20, within 0.1 %%: %d / 20\n", m_ref, accepted, close);
}

// 20 perturbed Case I starts, masses x U(0.85, 1.15), angles +- 5 deg, in both transcriptions (docs/validation.md).
void multiple_shooting_perturbed_starts() {
  const io::MissionFile base = io::load_mission(case_path("kslv2-case1.yaml"));
  for (auto t : {design::Transcription::single_shooting, design::Transcription::multiple_shooting}) {
    int refused = 0, converged = 0, at_optimum = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      std::mt19937 gen(seed);
      std::uniform_real_distribution<double> mass(0.85, 1.15), angle(-5.0, 5.0);
      io::MissionFile m = base;
      m.problem.transcription = t;
      for (auto& e : m.vehicle.elements) e.structural_mass_kg *= mass(gen);
      for (auto& ph : m.phases) {
        for (std::size_t j = 0; j < ph.steering.values.size(); j += 2) ph.steering.values[j] += angle(gen) * constants::deg;
        for (std::size_t j = 1; j < ph.steering.values.size(); j += 2) ph.steering.values[j] += angle(gen) * constants::deg;
      }
      try {
        design::LaunchProblem p(m);
        design::SolverOptions so;
        so.verbose = false;
        const auto o = design::optimize(p, design::Solver::ipopt, so);
        if (design::accepted(o.status) && o.reflown_constraints_hold) {
          ++converged;
          if (std::abs(o.flight.liftoff_mass_kg / 154406.0 - 1.0) < 5e-4) ++at_optimum;
        }
      } catch (const std::invalid_argument&) {
        ++refused;
      }
    }
    std::printf("%s: refused %d, converged %d, at the optimum %d of 20\n",
                t == design::Transcription::multiple_shooting ? "multiple shooting" : "single shooting", refused, converged, at_optimum);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const char* name = argc > 1 ? argv[1] : "";
  if (!std::strcmp(name, "case1-payload-sweep")) case1_payload_sweep();
  else if (!std::strcmp(name, "case1-perturbed-starts")) case1_perturbed_starts();
  else if (!std::strcmp(name, "multiple-shooting-perturbed-starts")) multiple_shooting_perturbed_starts();
  else {
    std::fprintf(stderr, "usage: liftoff_surveys case1-payload-sweep | case1-perturbed-starts | multiple-shooting-perturbed-starts\n");
    return 2;
  }
  return 0;
}

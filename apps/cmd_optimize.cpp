// liftoff optimize MISSION.yaml --out DIR [--solver NAME]: problem P_I, verified by re-flight.
#include <fmt/core.h>

#include <memory>

#include "commands.hpp"
#include "liftoff/design/continuation.hpp"
#include "liftoff/design/diagnosis.hpp"
#include "liftoff/design/interrupt.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/io/warm_start.hpp"
#include "liftoff/io/engineering_checks_json.hpp"
#include "liftoff/io/flight_report.hpp"
#include "liftoff/io/iteration_history.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/outcome_json.hpp"
#include "liftoff/io/output_dir.hpp"
#include "liftoff/trade/sensitivity.hpp"
#include "print_tables.hpp"

namespace liftoff::app {

void add_optimize(CLI::App& app, Action& action) {
  struct Opts {
    std::string mission, out, solver, initial_guess;
    bool quiet = false;
    int max_iterations = 0;
    int threads = -1;  // not given: the mission's optimize.threads
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("optimize", "simultaneous stage and trajectory optimisation (problem P_I)");
  cmd->add_option("mission", o->mission, "mission file (YAML) with an optimize section")->required();
  cmd->add_option("--out", o->out, "output directory (result.json, trajectory.csv, iterations.csv)")->required();
  cmd->add_option("--solver", o->solver, "ipopt or slsqp (default: the mission's, else ipopt)")
      ->check(CLI::IsMember(design::names<design::Solver>()));
  cmd->add_option("--max-iterations", o->max_iterations, "override the iteration limit (1..10000)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--initial-guess", o->initial_guess, "start from an earlier result directory (its result.json variables, by name)");
  cmd->add_flag("--quiet", o->quiet, "no iteration log");
  cmd->add_option("--threads", o->threads, "threads flying the multiple-shooting segments, 0 = the machine's cores "
                                           "(default: the mission's optimize.threads, else 0; results identical for any count)")
      ->check(CLI::Range(0, 64));
  cmd->callback([o, &action] {
    action = [o] {
      io::OutputDir out(o->out);  // checked before any work
      io::MissionFile m = io::load_mission(o->mission);
      if (!m.problem.present)
        throw io::InputError(fmt::format("{}: optimize: missing (required for liftoff optimize)", o->mission));
      if (!o->initial_guess.empty()) {  // io/warm_start.hpp
        const auto w = io::warm_started_from_dir(m, o->initial_guess);
        fmt::print(stderr, "  warm start from {}: {} variables mapped by name, {} from the program's guess\n", o->initial_guess, w.mapped, w.kept);
        m = w.mission;
      }
      for (const auto& note : m.problem.phrasing_notes) fmt::print(stderr, "  note: {}\n", note);  // design/phrasing.hpp
      if (o->threads >= 0) m.problem.threads = o->threads;  // overrides optimize.threads
      out.lock();
      // SIGINT, SIGTERM: the solve stops at its current iterate, which is re-flown and written as
      // usual with status interrupted; exit 128 + the signal (docs/reliability.md, "Signals").
      design::install_interrupt_handlers();
      design::SolverOptions so;
      so.max_iterations = o->max_iterations > 0 ? o->max_iterations : m.problem.max_iterations;
      so.tolerance = m.problem.tolerance;
      so.verbose = !o->quiet;
      const design::Solver solver = o->solver.empty() ? m.problem.solver : *design::parse_name<design::Solver>(o->solver);
      // A solve from the first guess, then the documented homotopy if it does not converge
      // (design/continuation.hpp); a failure is diagnosed in plain words (design/diagnosis.hpp).
      auto cont = design::solve_with_continuation(m, solver, so);
      const auto& outcome = cont.outcome;
      const design::LaunchProblem& problem = *cont.problem;
      nlohmann::json result = io::outcome_json(problem, outcome);
      result["continuation"] = cont.to_json();
      if (cont.continued)
        for (const auto& line : cont.log) fmt::print(stderr, "{}\n", line);
      const auto held = design::bounds_holding(problem, outcome);
      result["bound_warnings"] = design::default_bound_warnings(held);
      const int stopped_by = design::interrupt_signal();
      if (stopped_by) fmt::print(stderr, "  interrupted (signal {}): writing the point reached\n", stopped_by);
      if (!design::accepted(outcome.status) && !stopped_by) {
        auto d = design::diagnose(problem, outcome, solver, so, !cont.continued);
        if (cont.continued) design::add_continuation_findings(cont, d);  // design/continuation.hpp
        result["diagnosis"] = d.to_json();
        for (const auto& f : d.findings) fmt::print(stderr, "  diagnosis: {}\n", f);
      }
      result["engineering_checks"] = io::engineering_checks_json(outputs::engineering_checks(outcome.reflown.ok() ? outcome.reflown : outcome.flight, m, m.problem.declared_limits()));
      result["sensitivities"] = trade::sensitivities_json(problem, outcome);  // hook: trade/sensitivity.hpp
      io::ensure_finite(result);
      out.publish({{"trajectory.csv", io::trajectory_csv(outcome.flight, m)}, {"result.json", result.dump(2) + "\n"},
                   {"iterations.csv", io::iterations_csv(outcome.solve)}});
      print_optimization(result);
      fmt::print("{}", trade::sensitivities_table(result["sensitivities"], result["objective"]));
      if (!outcome.status_reason.empty()) fmt::print("  {}: {}\n", outcome.status, outcome.status_reason);
      for (const auto& w : result["bound_warnings"]) fmt::print("  warning: {}\n", w.get<std::string>());
      // Interrupted (also in a continuation step after a failed first solve): 128 + the signal.
      if (stopped_by && !design::accepted(outcome.status)) return design::interrupted_exit_code(stopped_by);
      return design::accepted(outcome.status) ? 0 : 1;  // docs/when-a-solve-fails.md
    };
  });
}

}  // namespace liftoff::app

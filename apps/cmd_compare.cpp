// liftoff stage MISSION.yaml --delta-v M_S [--json]: loss-free optimal staging (problem P_S).
// liftoff compare MISSION.yaml --out DIR: the sequential method against the simultaneous one (Tables 3-5).
#include <fmt/core.h>

#include <chrono>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "liftoff/sequential/mission_staging.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/io/flight_report.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/outcome_json.hpp"
#include "liftoff/io/output_dir.hpp"
#include "liftoff/io/sequential_json.hpp"
#include "liftoff/sequential/sequential.hpp"

namespace liftoff::app {
namespace {

nlohmann::json staging_json(const Mission& m, const staging::ParallelStagingResult& pr, const sequential::FairingBooking& b,
                            double jettison_fraction) {
  const auto& r = pr.serial;
  auto num = [](double v) -> nlohmann::json { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"mission", m.name},
                      {"total_delta_v_m_s", r.total_delta_v_m_s},
                      {"payload_mass_kg", r.payload_mass_kg},
                      {"fairing_mass_kg", b.present ? b.mass_kg : 0.0},
                      {"liftoff_mass_kg", r.liftoff_mass_kg},
                      {"lagrange_multiplier_m_s", num(r.lagrange_multiplier_m_s)}};
  if (b.present)
    j["fairing"] = {{"stage", m.vehicle.elements[b.stage_index].name},
                    {"jettison_fraction_of_stage_propellant", jettison_fraction}};
  j["stages"] = nlohmann::json::array();
  for (const auto& s : r.stages)
    j["stages"].push_back({{"name", s.name}, {"delta_v_m_s", s.delta_v_m_s}, {"mass_ratio", num(s.mass_ratio)},
                           {"structural_mass_kg", s.structural_mass_kg}, {"propellant_mass_kg", s.propellant_mass_kg},
                           {"initial_mass_kg", s.initial_mass_kg}});
  j["ignition_mass_bounded_stages"] = nlohmann::json::array();  // thrust-to-weight condition active (docs/models/staging.md 7)
  for (int k : r.active_ignition_bounds) j["ignition_mass_bounded_stages"].push_back(r.stages[k].name);
  if (!pr.boosters.empty()) {
    j["boosters"] = nlohmann::json::array();
    const int n = static_cast<int>(r.stages.size());
    for (std::size_t g = 0; g < pr.boosters.size(); ++g) {
      const auto& s = pr.boosters[g];
      const int count = m.vehicle.elements[n + g].count;
      j["boosters"].push_back({{"name", s.name}, {"count", count}, {"delta_v_m_s", s.delta_v_m_s},
                               {"structural_mass_kg", s.structural_mass_kg}, {"propellant_mass_kg", s.propellant_mass_kg},
                               {"structural_mass_per_unit_kg", s.structural_mass_kg / count},
                               {"propellant_mass_per_unit_kg", s.propellant_mass_kg / count},
                               {"initial_mass_kg", s.initial_mass_kg}});
    }
    j["core_propellant_at_last_booster_separation_kg"] = pr.core_propellant_at_last_separation_kg;
    j["boosters_held_at_file_size"] = pr.held_groups;
  }
  return j;
}

std::string stage_list(const nlohmann::json& r, const char* key) {
  if (!r.contains("stages")) return "-";
  std::string s;
  for (const auto& st : r["stages"]) {
    if (!s.empty()) s += ", ";
    s += st.contains(key) && st[key].is_number() ? fmt::format("{:.0f}", st[key].get<double>()) : "-";
  }
  return "[" + s + "]";
}

std::string number(const nlohmann::json& r, const char* key, const char* f = "{:.0f}") {
  return r.contains(key) && r[key].is_number() ? fmt::format(fmt::runtime(f), r[key].get<double>()) : "-";
}

void print_compare(const Mission& m, const nlohmann::json& seq, const nlohmann::json& sim) {
  fmt::print("\n{}\n", m.name);
  fmt::print("  sequential:   {} ({})\n", seq["status"].get<std::string>(), seq["message"].get<std::string>());
  fmt::print("  simultaneous: {}\n", sim["status"].get<std::string>());
  auto row3 = [](const std::string& a, const std::string& b, const std::string& c) {
    fmt::print("  {:<22} {:>30} {:>30}\n", a, b, c);
  };
  row3("Parameter", "Sequential optimization", "Simultaneous optimization");
  row3("V_f - V_i, m/s", number(seq, "vf_minus_vi_m_s"), number(sim, "vf_minus_vi_m_s"));
  row3("delta-v loss, m/s", number(seq, "delta_v_loss_m_s"), number(sim, "delta_v_loss_m_s"));
  row3("delta-v_k, m/s", stage_list(seq, "delta_v_m_s"), stage_list(sim, "delta_v_m_s"));
  row3("m_s,k, kg", stage_list(seq, "structural_mass_kg"), stage_list(sim, "structural_mass_kg"));
  row3("m_p,k, kg", stage_list(seq, "propellant_mass_kg"), stage_list(sim, "propellant_mass_kg"));
  row3("Lift-off mass, kg", number(seq, "liftoff_mass_kg"), number(sim, "liftoff_mass_kg"));
  row3("Payload mass, kg", number(seq, "payload_mass_kg"), number(sim, "payload_mass_kg"));
  row3("Iterations", fmt::format("{}", seq["iterations"].get<int>()), fmt::format("{}", sim["iterations"].get<int>()));
  row3("Run time, s", number(seq, "wall_time_s", "{:.2f}"), number(sim, "wall_time_s", "{:.2f}"));
  fmt::print("\n  sequential history: iteration, lift-off mass, trajectory payload (error), losses per stage\n");
  for (const auto& h : seq["history"]) {
    std::string losses;
    for (const auto& s : h["stages"])
      losses += s["loss_m_s"].is_number() ? fmt::format(" {:.1f}", s["loss_m_s"].get<double>()) : " -";
    const bool has_pl = h["payload_optimal_kg"].is_number();
    fmt::print("   {:3d} {:10.1f} kg  {:>10} kg ({:>9})  losses{} m/s  [{}]\n", h["iteration"].get<int>(),
               h["liftoff_mass_kg"].get<double>(),
               has_pl ? fmt::format("{:.2f}", h["payload_optimal_kg"].get<double>()) : "-",
               has_pl ? fmt::format("{:+.4f} %", 100 * h["payload_error"].get<double>()) : "-", losses,
               h["trajectory_status"].get<std::string>());
  }
}

// --initial-losses: one finite, non-negative loss per serial stage, below the ideal velocity of a
// launcher (20 km/s), checked before any solve (issue 24).
void check_initial_losses(const std::vector<double>& losses, const Mission& m) {
  if (losses.empty()) return;
  int stages = 0;
  try {
    stages = sequential::number_of_stages(m);
  } catch (const std::invalid_argument&) {
    return;  // the sequential run reports it, and compare still solves the simultaneous case
  }
  if (int(losses.size()) != stages)
    throw io::InputError(fmt::format("--initial-losses: {} value(s) given; the mission has {} serial stage(s), one loss each",
                                     losses.size(), stages));
  for (std::size_t k = 0; k < losses.size(); ++k)
    if (!std::isfinite(losses[k]) || losses[k] < 0.0 || losses[k] > 20000.0)
      throw io::InputError(fmt::format("--initial-losses: value {} ({}) must be a finite loss in [0, 20000] m/s", k + 1, losses[k]));
}

// liftoff compare MISSION --out DIR: the sequential method against the simultaneous one.
void add_compare(CLI::App& app, Action& action) {
  struct Opts {
    std::string mission, out, solver;
    int max_iterations = 50;
    std::vector<double> initial_losses;
    double relaxation = 1.0;
    bool quiet = false, solver_log = false, no_twr = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("compare", "the sequential staging-trajectory method against the simultaneous one");
  cmd->add_option("mission", o->mission, "mission file (YAML) with an optimize section (min_liftoff_mass: the comparison)")->required();
  cmd->add_option("--out", o->out, "output directory (compare.json)")->required();
  cmd->add_option("--solver", o->solver, "ipopt or slsqp (default: the mission's, else ipopt)")
      ->check(CLI::IsMember(design::names<design::Solver>()));
  cmd->add_option("--max-iterations", o->max_iterations, "iteration limit of the sequential loop (default 50)");
  cmd->add_option("--initial-losses", o->initial_losses, "losses of the first sizing per stage, m/s (default: estimated, docs/sequential.md)");
  cmd->add_option("--relaxation", o->relaxation, "loss update factor in (0, 1] (default 1: plain substitution)");
  cmd->add_flag("--quiet", o->quiet, "no iteration log");
  cmd->add_flag("--no-thrust-to-weight", o->no_twr, "the sequential sizing's P_S without the thrust-to-weight condition");
  cmd->add_flag("--solver-log", o->solver_log, "the solver's log of every trajectory optimisation");
  cmd->callback([o, &action] {
    action = [o] {
      { io::OutputDir check_out(o->out); }  // --out checked before any work (issue 15)
      const io::MissionFile m = io::load_mission(o->mission);
      if (!m.problem.present)
        throw io::InputError(fmt::format("{}: optimize: an optimize section is required for liftoff compare", o->mission));
      // A fixed vehicle (max_payload, max_final_mass): nothing to size, so the sequential loop reduces to its trajectory step,
      // which is the simultaneous max-payload solve itself (docs/sequential.md, "Fixed vehicles").
      const bool fixed_vehicle = m.problem.objective != design::Objective::min_liftoff_mass;
      if (o->max_iterations < 1) throw io::InputError("--max-iterations must be at least 1");
      if (!(o->relaxation > 0 && o->relaxation <= 1)) throw io::InputError("--relaxation must lie in (0, 1]");
      if (!fixed_vehicle) check_initial_losses(o->initial_losses, m);  // before any solve, nothing written
      const design::Solver solver = o->solver.empty() ? m.problem.solver : *design::parse_name<design::Solver>(o->solver);

      sequential::SequentialOptions so;
      so.initial_losses_m_s = o->initial_losses;
      so.max_iterations = o->max_iterations;
      so.relaxation = o->relaxation;
      so.solver = solver;
      so.verbose = !o->quiet;
      so.inner_verbose = o->solver_log;
      so.thrust_to_weight = !o->no_twr;
      sequential::SequentialResult seq;
      try {
        if (fixed_vehicle) {
          seq.status = sequential::SequentialStatus::not_applicable;
          seq.stopped_step = sequential::SequentialStep::input;
          seq.cause = "the vehicle is fixed (objective max_payload or max_final_mass): there are no stages to size, "
                      "and the sequential method's trajectory step is the simultaneous solve itself; compare the "
                      "min_liftoff_mass variant of the mission";
          seq.message = seq.cause;
        } else {
          seq = sequential::run(m, so);
        }
      } catch (const std::invalid_argument& e) {
        // A valid mission the sequential method cannot take (e.g. a booster arrangement optimal staging does
        // not model): say why, and still report the simultaneous result.
        seq.status = sequential::SequentialStatus::unsupported;
        seq.message = e.what();
        seq.cause = e.what();
        seq.stopped_step = sequential::SequentialStep::input;
      }
      nlohmann::json seq_j = io::sequential_json(seq);

      const auto t0 = std::chrono::steady_clock::now();
      design::LaunchProblem problem(m);
      design::SolverOptions dso;
      dso.max_iterations = m.problem.max_iterations;
      dso.tolerance = m.problem.tolerance;
      dso.verbose = false;
      const auto outcome = design::optimize(problem, solver, dso);
      nlohmann::json sim_j = io::outcome_json(problem, outcome);
      sim_j["method"] = "simultaneous";
      sim_j["iterations"] = outcome.solve.iterations;
      sim_j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      nlohmann::json j = {{"mission", m.name}, {"source_file", o->mission}, {"sequential", seq_j}, {"simultaneous", sim_j}};
      io::ensure_finite(j);
      // Each method's trajectory beside compare.json, for the overlay plot (paper Fig. 5).
      std::vector<std::pair<std::string, std::string>> files = {{"compare.json", j.dump(2) + "\n"}};
      files.push_back({"simultaneous/trajectory.csv", io::trajectory_csv(outcome.flight, m)});
      files.push_back({"simultaneous/result.json", sim_j.dump(2) + "\n"});
      if (seq.design_flown) {
        const auto seq_flight = flight::simulate(seq.final_mission, flight::nominal_inputs(seq.final_mission));
        files.push_back({"sequential/trajectory.csv", io::trajectory_csv(seq_flight, seq.final_mission)});
        files.push_back({"sequential/result.json", seq_j.dump(2) + "\n"});
      }
      io::write_outputs(o->out, files);
      print_compare(m, seq_j, sim_j);
      const bool seq_ok = seq.status == sequential::SequentialStatus::converged ||
                          seq.status == sequential::SequentialStatus::not_applicable;
      return seq_ok && design::accepted(outcome.status) ? 0 : 1;
    };
  });
}
}  // namespace

void add_staging(CLI::App& app, Action& action) {
  {
    struct Opts {
      std::string mission;
      double delta_v = 0;
      bool json = false, no_twr = false;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("stage", "loss-free optimal staging of the mission's stages (problem P_S)");
    cmd->add_option("mission", o->mission, "mission file (YAML)")->required();
    cmd->add_option("--delta-v", o->delta_v, "total ideal delta-v [m/s]")->required();
    cmd->add_flag("--json", o->json, "print the sizing as JSON");
    cmd->add_flag("--no-thrust-to-weight", o->no_twr,
                  "P_S without the thrust-to-weight condition (stages above the first no heavier at ignition than in the file)");
    cmd->callback([o, &action] {
      action = [o] {
        const Mission m = io::load_mission(o->mission);
        if (!(o->delta_v > 0) || !std::isfinite(o->delta_v))
          throw io::InputError(fmt::format("--delta-v must be a positive number of m/s (got {})", o->delta_v));
        staging::ParallelStagingResult pr;
        sequential::FairingBooking b;
        double fraction = 0;
        try {
          b = sequential::fairing_booking(m);
          pr = sequential::loss_free_staging(m, o->delta_v, !o->no_twr);
          if (b.present)
            fraction = sequential::fairing_spec(m, b, pr.serial.stages[b.stage_index].propellant_mass_kg, &pr.boosters)
                           .jettison_fraction_of_stage_propellant;
        } catch (const std::invalid_argument& e) {
          const std::string what = e.what();
          throw io::InputError(what.rfind(o->mission, 0) == 0 ? what : fmt::format("{}: {}", o->mission, what));
        }
        const auto& r = pr.serial;
        const nlohmann::json j = staging_json(m, pr, b, fraction);
        io::ensure_finite(j);
        if (o->json) {
          fmt::print("{}\n", j.dump(2));
          return 0;
        }
        fmt::print("\n{}: optimal staging for a total ideal delta-v of {:.1f} m/s (no losses)\n", m.name, r.total_delta_v_m_s);
        fmt::print("  payload {:.1f} kg", r.payload_mass_kg);
        if (b.present)
          fmt::print(", fairing {:.1f} kg dropped by {} after {:.4f} of its propellant", b.mass_kg,
                     m.vehicle.elements[b.stage_index].name, fraction);
        fmt::print("\n  {:<10} {:>10} {:>10} {:>12} {:>12} {:>14}\n", "stage", "dv, m/s", "mass ratio", "m_s, kg", "m_p, kg",
                   "m_initial, kg");
        for (const auto& s : r.stages)
          fmt::print("  {:<10} {:>10.1f} {:>10.5f} {:>12.1f} {:>12.1f} {:>14.1f}\n", s.name, s.delta_v_m_s, s.mass_ratio,
                     s.structural_mass_kg, s.propellant_mass_kg, s.initial_mass_kg);
        for (const auto& s : pr.boosters)
          fmt::print("  {:<10} {:>10.1f} {:>10} {:>12.1f} {:>12.1f} {:>14.1f}  (booster group, all units)\n", s.name,
                     s.delta_v_m_s, "-", s.structural_mass_kg, s.propellant_mass_kg, s.initial_mass_kg);
        for (int k : r.active_ignition_bounds)
          fmt::print("  {}: held at its thrust-to-weight bound (mass at ignition {:.1f} kg, the file's; docs/models/staging.md)\n",
                     r.stages[k].name, r.stages[k].initial_mass_kg);
        for (const auto& g : pr.held_groups)
          fmt::print("  {}: held at the file's size (the loss-free optimum drops it; docs/sequential.md)\n", g);
        if (!pr.boosters.empty())
          fmt::print("  core propellant left at the last booster separation {:.1f} kg\n", pr.core_propellant_at_last_separation_kg);
        fmt::print("  lift-off mass {:.1f} kg\n", r.liftoff_mass_kg);
        return 0;
      };
    });
  }
  add_compare(app, action);  // liftoff compare (above)
}

}  // namespace liftoff::app

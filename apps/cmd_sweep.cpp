// liftoff sweep MISSION.yaml --set KEY=SPEC [--set ...] --out DIR [--jobs N]: a trade study
// (src/liftoff/trade, docs/trade-studies.md). Every point is checked before any is solved;
// the results are written when all are done (sweep.csv, sweep.json, points/NNNN/), then
// the plots of the objective against each key (python/liftoff/sweep_plot.py).
#include <fmt/core.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/io/flight_report.hpp"
#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/trade/sweep.hpp"

namespace liftoff::app {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw io::InputError(fmt::format("{}: cannot read the file", path));
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

nlohmann::json plan_json(const trade::SweepPlan& plan) {
  nlohmann::json j;
  j["mission"] = plan.file;
  j["keys"] = nlohmann::json::array();
  for (const auto& a : plan.grid.axes) j["keys"].push_back({{"key", a.key.text}, {"values", a.values}});
  j["anchor"] = plan.anchor;
  j["parent"] = plan.parent;
  j["order"] = "grid order: first key outermost; continuation tree: see docs/trade-studies.md";
  return j;
}

}  // namespace

void add_sweep(CLI::App& app, Action& action) {
  struct Opts {
    std::string mission, out, solver;
    std::vector<std::string> sets;
    int jobs = 1, max_iterations = 0;
    bool no_plot = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("sweep", "trade study: solve the mission over a grid of values, with continuation");
  cmd->add_option("mission", o->mission, "mission file (YAML) with an optimize section")->required();
  cmd->add_option("--set", o->sets, "KEY=START:STOP:STEP or KEY=V1,V2,... (KEY a path into the mission file); "
                                    "several make a grid")->required();
  cmd->add_option("--out", o->out, "output directory (sweep.csv, sweep.json, points/, plots)")->required();
  cmd->add_option("--jobs", o->jobs, "points solved at once, each in its own process (the results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--solver", o->solver, "ipopt or slsqp (default: the mission's)")->check(CLI::IsMember(design::names<design::Solver>()));
  cmd->add_option("--max-iterations", o->max_iterations, "override the iteration limit of every point");
  cmd->add_flag("--no-plot", o->no_plot, "do not draw the plots");
  cmd->callback([o, &action] {
    action = [o] {
      std::vector<trade::SweepAxis> axes;
      for (const auto& s : o->sets) axes.push_back(trade::parse_set(s));
      const trade::SweepPlan plan = trade::plan_sweep(read_text(o->mission), o->mission, std::move(axes));
      fmt::print("sweep: {} point(s), {} job(s); continuation from point {}\n", plan.grid.size(), o->jobs,
                 plan.grid.point(plan.anchor));
      trade::SweepOptions so;
      so.jobs = o->jobs;
      so.point = {o->solver.empty() ? std::nullopt : design::parse_name<design::Solver>(o->solver), o->max_iterations};
      std::size_t done = 0;
      so.on_done = [&](std::size_t p, const trade::PointResult& r) {
        std::string values;
        for (double v : plan.grid.values(p)) values += (values.empty() ? "" : ", ") + trade::number_text(v);
        const double m0 = r.result.is_object() && r.result["liftoff_mass_kg"].is_number() ? r.result["liftoff_mass_kg"].get<double>() : NAN;
        fmt::print("  [{:>3}/{}] point {:>3} ({}): {:<15} lift-off {:>10.1f} kg  {:>4} it  {:.2f} s  from {}{}\n", ++done,
                   plan.grid.size(), p, values, r.status, m0, r.total_iterations, r.wall_time_s, r.start,
                   r.warm_from >= 0 ? fmt::format(" {}", r.warm_from) : "");
        if (!r.diagnosis.empty()) fmt::print("        diagnosis: {}\n", r.diagnosis);
        std::fflush(stdout);
      };
      const auto results = trade::run_sweep(plan, so);
      std::vector<std::pair<std::string, std::string>> files;
      files.push_back({"sweep.csv", trade::sweep_csv(plan, results)});
      files.push_back({"sweep.json", plan_json(plan).dump(2) + "\n"});
      int failed = 0;
      for (std::size_t p = 0; p < results.size(); ++p) {
        if (!design::accepted(results[p].status)) ++failed;
        if (results[p].result.is_null()) continue;
        files.push_back({trade::point_folder(p) + "/result.json", results[p].result.dump(2) + "\n"});
        files.push_back({trade::point_folder(p) + "/trajectory.csv", results[p].trajectory_csv});
      }
      io::write_outputs(o->out, files);
      fmt::print("sweep: {} of {} point(s) optimal; {}/sweep.csv\n", results.size() - failed, results.size(), o->out);
      if (!o->no_plot && run_python_module("liftoff.sweep_plot", {o->out}) != 0)
        fmt::print(stderr, "warning: the sweep plots could not be drawn (python3-matplotlib?)\n");
      return failed == 0 ? 0 : 1;
    };
  });
}

}  // namespace liftoff::app

// liftoff simulate MISSION.yaml --out DIR: fly the mission with the steering in the file.
#include <fmt/core.h>

#include <memory>

#include "commands.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/engineering_checks_json.hpp"
#include "liftoff/io/flight_report.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/output_dir.hpp"
#include "liftoff/outputs/flight_status.hpp"
#include "print_tables.hpp"

namespace liftoff::app {

void add_simulate(CLI::App& app, Action& action) {
  struct Opts {
    std::string mission, out;
    bool adaptive = false, json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("simulate", "fly a mission with the steering given in the file");
  cmd->add_option("mission", o->mission, "mission file (YAML)")->required();
  cmd->add_option("--out", o->out, "output directory (trajectory.csv, summary.json)")->required();
  cmd->add_flag("--adaptive", o->adaptive, "use the adaptive reference integrator instead of fixed RK4");
  cmd->add_flag("--json", o->json, "print the summary as JSON");
  cmd->callback([o, &action] {
    action = [o] {
      io::OutputDir out(o->out);  // checked before any work
      const io::MissionFile m = io::load_mission(o->mission);
      out.lock();
      const auto inputs = flight::nominal_inputs(m);
      flight::SimulationOptions so;
      so.adaptive = o->adaptive;
      so.output_step_s = m.integration.output_step_s;
      const auto fr = flight::simulate(m, inputs, so);
      nlohmann::json summary = io::flight_json(fr, m, inputs);
      summary["engineering_checks"] = io::engineering_checks_json(outputs::engineering_checks(fr, m, m.problem.declared_limits()));
      io::ensure_finite(summary);
      out.publish({{"trajectory.csv", io::trajectory_csv(fr, m)}, {"summary.json", summary.dump(2) + "\n"}});
      if (o->json) fmt::print("{}\n", summary.dump(2));
      else print_flight_summary(summary);
      if (!fr.ok()) {
        fmt::print(stderr, "flight did not complete: {}\n", fr.message);
        return 1;
      }
      return 0;
    };
  });
}

}  // namespace liftoff::app

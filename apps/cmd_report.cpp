// liftoff report DIR [--out FILE], and `liftoff optimize ... --report`: one self-contained page per
// result (report.html: the tables, checks, prices, interactive profiles and map, a dispersion's or a
// sweep's charts), written by the Python package (python/liftoff/report.py) as `liftoff plot` is
// (run_python_module, cmd_plot.cpp). The page inlines plotly.js and its data: it needs no network.
// See docs/plots.md.
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "liftoff/io/output_dir.hpp"

namespace liftoff::app {
namespace {

namespace fs = std::filesystem;

int write_report(const std::string& dir, const std::string& out) {
  require_result_dir(dir);
  const std::string target = out.empty() ? (fs::path(dir) / "report.html").string() : out;
  int rc = 0;
  // Written beside the target and renamed onto it (io/output_dir.hpp): never through a link.
  io::publish_file(target, [&](const std::string& staged) {
    rc = run_python_module("liftoff.report", {dir, "--out", staged, "--print-as", target});
    return rc == 0;
  });
  return rc;
}

}  // namespace

void add_report(CLI::App& app, Action& action) {
  struct Opts {
    std::string dir, out;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "report", "write report.html of a result, dispersion or sweep folder: tables, checks and interactive charts in one "
                "self-contained page");
  cmd->add_option("dir", o->dir, "folder of liftoff optimize, simulate, dispersion or sweep")->required();
  cmd->add_option("--out", o->out, "the page to write (default: DIR/report.html)");
  cmd->callback([o, &action] { action = [o] { return write_report(o->dir, o->out); }; });

  // optimize --report: the same page into the result folder once the solve has written it. The
  // program's own final callback runs after the subcommand's, which has set the solve's action.
  CLI::App* optimize = nullptr;
  try {
    optimize = app.get_subcommand("optimize");
  } catch (const CLI::OptionNotFound&) {
    return;
  }
  auto want = std::make_shared<bool>(false);
  optimize->add_flag("--report", *want, "also write report.html into the output folder (liftoff report)");
  app.final_callback([optimize, want, &action] {
    if (!*want || !optimize->parsed() || !action) return;
    const std::string out = optimize->get_option("--out")->as<std::string>();
    action = [solve = action, out] {
      const int rc = solve();
      std::error_code ec;
      if (!fs::exists(fs::path(out) / "result.json", ec)) return rc;
      const int report_rc = write_report(out, "");
      return rc != 0 ? rc : report_rc;
    };
  });
}

}  // namespace liftoff::app

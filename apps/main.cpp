// liftoff: simultaneous stage and trajectory design of launch vehicles.
// Exit codes: 0 success, 1 a solve or flight that did not succeed, 2 bad input.
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "liftoff/io/provenance.hpp"
#include "liftoff/io/yaml_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"liftoff: simultaneous stage and trajectory optimisation of launch vehicles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", liftoff::io::version_text(), "print the version of liftoff and its solvers");
  liftoff::app::Action action;
  liftoff::app::add_simulate(app, action);
  liftoff::app::add_optimize(app, action);
  liftoff::app::add_staging(app, action);
  liftoff::app::add_plots(app, action);
  liftoff::app::add_calculators(app, action);
  liftoff::app::add_sweep(app, action);
  liftoff::app::add_dispersion(app, action);
  liftoff::app::add_sequence(app, action);
  liftoff::app::add_report(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    return action ? action() : 0;
  } catch (const liftoff::io::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}

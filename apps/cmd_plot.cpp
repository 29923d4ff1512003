// liftoff plot / liftoff kml (not yet built).
#include "commands.hpp"
namespace liftoff::app {
void add_plots(CLI::App&, Action&) {}
}  // namespace liftoff::app

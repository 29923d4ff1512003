// liftoff stage / liftoff compare: optimal staging and the sequential baseline (not yet built).
#include "commands.hpp"
namespace liftoff::app {
void add_staging(CLI::App&, Action&) {}
}  // namespace liftoff::app

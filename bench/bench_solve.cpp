// End-to-end solves of the paper's cases (solve + re-flight), per case and solver; the
// reported figure is the median of the repetitions (wall time), with the iteration count.
#include <benchmark/benchmark.h>

#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

static void BM_Solve(benchmark::State& state, const char* file, const char* solver) {
  const Mission m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + file);
  design::SolverOptions so;
  so.verbose = false;
  int iterations = 0;
  std::string status;
  for (auto _ : state) {
    design::LaunchProblem p(m);
    const auto o = design::optimize(p, solver, so);
    iterations = o.solve.iterations;
    status = o.status;
  }
  state.counters["iterations"] = iterations;
  state.SetLabel(status);
}
BENCHMARK_CAPTURE(BM_Solve, case1_ipopt, "kslv2-case1.yaml", "ipopt")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case2_ipopt, "kslv2-case2.yaml", "ipopt")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case3_ipopt, "kslv2-case3.yaml", "ipopt")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case1_slsqp, "kslv2-case1.yaml", "slsqp")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case2_slsqp, "kslv2-case2.yaml", "slsqp")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case3_slsqp, "kslv2-case3.yaml", "slsqp")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();

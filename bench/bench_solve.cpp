// End-to-end solves of the paper's cases (solve + re-flight), per case and solver; the
// reported figure is the median of the repetitions (wall time), with the iteration count.
#include <benchmark/benchmark.h>

#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

static void BM_Solve(benchmark::State& state, const char* file, design::Solver solver) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + file);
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
BENCHMARK_CAPTURE(BM_Solve, case1_ipopt, "kslv2-case1.yaml", design::Solver::ipopt)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case2_ipopt, "kslv2-case2.yaml", design::Solver::ipopt)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case3_ipopt, "kslv2-case3.yaml", design::Solver::ipopt)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
// The same solves in single shooting (multiple shooting is the default above).
static void BM_SolveSingleShooting(benchmark::State& state, const char* file) {
  io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + file);
  m.problem.transcription = design::Transcription::single_shooting;
  m.problem.transcription_given = true;
  design::SolverOptions so;
  so.verbose = false;
  int iterations = 0;
  for (auto _ : state) {
    design::LaunchProblem p(m);
    iterations = design::optimize(p, design::Solver::ipopt, so).solve.iterations;
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK_CAPTURE(BM_SolveSingleShooting, case1_ipopt_ss, "kslv2-case1.yaml")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_SolveSingleShooting, case2_ipopt_ss, "kslv2-case2.yaml")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_SolveSingleShooting, case3_ipopt_ss, "kslv2-case3.yaml")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case1_slsqp, "kslv2-case1.yaml", design::Solver::slsqp)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case2_slsqp, "kslv2-case2.yaml", design::Solver::slsqp)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Solve, case3_slsqp, "kslv2-case3.yaml", design::Solver::slsqp)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();

// liftoff compare per case: the sequential loop (iterations of staging + trajectory
// optimisation) beside the simultaneous solve.
#include "liftoff/sequential/sequential.hpp"

static void BM_Compare(benchmark::State& state, const char* file) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + file);
  sequential::SequentialOptions so;
  so.verbose = false;
  design::SolverOptions dso;
  dso.verbose = false;
  int seq_iterations = 0, sim_iterations = 0;
  double seq_s = 0, sim_s = 0;
  std::string status;
  for (auto _ : state) {
    const auto seq = sequential::run(m, so);
    seq_iterations = static_cast<int>(seq.history.size());
    seq_s = seq.wall_time_s;
    status = std::string(design::name_of(seq.status));
    design::LaunchProblem p(m);
    const auto o = design::optimize(p, design::Solver::ipopt, dso);
    sim_iterations = o.solve.iterations;
    sim_s = o.wall_time_s;
  }
  state.counters["seq_iterations"] = seq_iterations;
  state.counters["seq_s"] = seq_s;
  state.counters["sim_iterations"] = sim_iterations;
  state.counters["sim_s"] = sim_s;
  state.SetLabel("sequential " + status);
}
BENCHMARK_CAPTURE(BM_Compare, case1, "kslv2-case1.yaml")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Compare, case2, "kslv2-case2.yaml")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK_CAPTURE(BM_Compare, case3, "kslv2-case3.yaml")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();

// One NLP evaluation of the paper's cases at the first guess, per transcription: the values
// (objective + constraints: one double flight) and the derivatives (gradient + Jacobian: one
// forward-AD flight). Each iteration perturbs x in its last bit so that the problem's
// per-x caches do not answer; the buffers stay those of the problem (as in a solve).
#include <benchmark/benchmark.h>

#include <cmath>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {

design::LaunchProblem make_problem(const char* file, design::Transcription t) {
  io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + file);
  m.problem.transcription = t;
  m.problem.transcription_given = true;
  return design::LaunchProblem(m);
}

void BM_Values(benchmark::State& state, const char* file, design::Transcription t) {
  auto p = make_problem(file, t);
  Eigen::VectorXd x = p.initial_point(), g;
  for (auto _ : state) {
    x(0) = std::nextafter(x(0), 2.0);
    benchmark::DoNotOptimize(p.objective(x));
    p.constraints(x, g);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["rows"] = double(g.size());
}

void BM_Derivatives(benchmark::State& state, const char* file, design::Transcription t) {
  auto p = make_problem(file, t);
  Eigen::VectorXd x = p.initial_point(), grad;
  Eigen::MatrixXd jac;
  for (auto _ : state) {
    x(0) = std::nextafter(x(0), 2.0);
    p.gradient(x, grad);
    p.jacobian(x, jac);
    benchmark::DoNotOptimize(jac.data());
  }
  state.counters["variables"] = double(x.size());
}

constexpr auto kMS = design::Transcription::multiple_shooting;
constexpr auto kSS = design::Transcription::single_shooting;

}  // namespace

#define LIFTOFF_EVAL_BENCH(fn, name, file, t) \
  BENCHMARK_CAPTURE(fn, name, file, t)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)
LIFTOFF_EVAL_BENCH(BM_Values, case1_ms, "kslv2-case1.yaml", kMS);
LIFTOFF_EVAL_BENCH(BM_Values, case1_ss, "kslv2-case1.yaml", kSS);
LIFTOFF_EVAL_BENCH(BM_Derivatives, case1_ms, "kslv2-case1.yaml", kMS);
LIFTOFF_EVAL_BENCH(BM_Derivatives, case1_ss, "kslv2-case1.yaml", kSS);
LIFTOFF_EVAL_BENCH(BM_Values, case2_ms, "kslv2-case2.yaml", kMS);
LIFTOFF_EVAL_BENCH(BM_Derivatives, case2_ms, "kslv2-case2.yaml", kMS);
LIFTOFF_EVAL_BENCH(BM_Values, case3_ms, "kslv2-case3.yaml", kMS);
LIFTOFF_EVAL_BENCH(BM_Derivatives, case3_ms, "kslv2-case3.yaml", kMS);

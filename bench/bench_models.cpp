// Google Benchmark: one whole reference flight (double and AD), one IIP, one atmosphere call.
#include <benchmark/benchmark.h>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/design/launch_problem.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/outputs/impact_point.hpp"

using namespace liftoff;

namespace {
const io::MissionFile& reference() {
  static const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-reference.yaml");
  return m;
}
}  // namespace

static void BM_ReferenceFlight(benchmark::State& state) {
  const io::MissionFile& m = reference();
  const auto in = flight::nominal_inputs(m);
  for (auto _ : state) benchmark::DoNotOptimize(flight::simulate(m, in).final.mass_kg);
}
BENCHMARK(BM_ReferenceFlight)->Unit(benchmark::kMillisecond);

static void BM_Case1JacobianEvaluation(benchmark::State& state) {
  // One flight on AutoDiff scalars: objective, constraints and their exact derivatives.
  static const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case1.yaml");
  design::LaunchProblem p(m);
  Eigen::VectorXd x = p.initial_point();
  Eigen::MatrixXd jac;
  for (auto _ : state) {
    x(0) += 1e-9;  // a new point each time (the problem caches by x)
    p.jacobian(x, jac);
    benchmark::DoNotOptimize(jac(0, 0));
  }
}
BENCHMARK(BM_Case1JacobianEvaluation)->Unit(benchmark::kMillisecond);

static void BM_AnalyticIip(benchmark::State& state) {
  const earth::EarthModel e;
  Vec3d r(-3.3e6, 4.2e6, 3.6e6), v(-800.0, -900.0, -1700.0);  // about 70 km up, sub-orbital
  for (auto _ : state) {
    r.x() += 1e-6;
    benchmark::DoNotOptimize(outputs::analytic_iip_ellipsoid(r, v, 120.0, e));
  }
}
BENCHMARK(BM_AnalyticIip);

static void BM_AnalyticIipSphere(benchmark::State& state) {
  const earth::EarthModel e = earth::EarthModel::sphere();
  Vec3d r(-3.3e6, 4.2e6, 3.6e6), v(-800.0, -900.0, -1700.0);  // about 70 km up, sub-orbital
  for (auto _ : state) {
    r.x() += 1e-6;
    benchmark::DoNotOptimize(outputs::analytic_iip(r, v, 120.0, e, e.equatorial_radius_m));
  }
}
BENCHMARK(BM_AnalyticIipSphere);

static void BM_Us1976(benchmark::State& state) {
  const atmosphere::Us1976 atm;
  double h = 0.0;
  for (auto _ : state) {
    h = h > 120e3 ? 0.0 : h + 37.0;
    benchmark::DoNotOptimize(atm.at(h).density_kg_m3);
  }
}
BENCHMARK(BM_Us1976);

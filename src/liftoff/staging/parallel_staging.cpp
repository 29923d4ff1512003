// Parallel staging: strap-on booster groups beside the core (problem P_S and sizing). docs/models/staging.md sec. 5.
#include "liftoff/staging/parallel_staging.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace liftoff::staging {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail(const char* where, const std::string& what) {
  throw std::invalid_argument(std::string(where) + ": " + what);
}

void validate(const char* where, const ParallelVehicle& v) {
  if (v.stages.empty()) fail(where, "the vehicle has no core stage");
  if (!(v.core_mass_flow_kg_s > 0) || !std::isfinite(v.core_mass_flow_kg_s))
    fail(where, "the core '" + v.stages[0].name + "' needs a positive mass flow (booster phases burn beside it)");
  for (std::size_t g = 0; g < v.boosters.size(); ++g) {
    const BoosterSpec& b = v.boosters[g];
    const std::string label = "booster group " + std::to_string(g + 1) + " '" + b.name + "'";
    if (!(b.exhaust_velocity_m_s > 0) || !std::isfinite(b.exhaust_velocity_m_s))
      fail(where, label + ": exhaust velocity must be a finite value > 0");
    if (!(b.structural_fraction > 0 && b.structural_fraction < 1))
      fail(where, label + ": structural fraction must lie in the open interval (0,1)");
    if (!(b.mass_flow_kg_s > 0) || !std::isfinite(b.mass_flow_kg_s))
      fail(where, label + ": mass flow must be a finite value > 0");
    if (b.lit_by < -1 || b.lit_by >= static_cast<int>(g))
      fail(where, label + ": lit_by must be -1 (lift-off) or the index of an earlier group");
    if (!std::isfinite(b.fixed_propellant_kg)) fail(where, label + ": a held propellant mass must be finite");
  }
}

// Golden-section minimisation of f on [a, b] after a coarse scan (f may be +inf on infeasible parts; the
// feasible part is assumed to be one interval on which f is unimodal). Returns the minimiser.
double scan_golden_min(const std::function<double(double)>& f, double a, double b, double* fmin) {
  constexpr int kScan = 24;
  double best_x = a;
  double best_f = kInf;
  int best_i = 0;
  for (int i = 0; i <= kScan; ++i) {
    const double x = a + (b - a) * i / kScan;
    const double fx = f(x);
    if (fx < best_f) {
      best_f = fx;
      best_x = x;
      best_i = i;
    }
  }
  if (!std::isfinite(best_f)) {
    *fmin = kInf;
    return a;
  }
  double lo = a + (b - a) * std::max(best_i - 1, 0) / kScan;
  double hi = a + (b - a) * std::min(best_i + 1, kScan) / kScan;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - r * (hi - lo);
  double x2 = lo + r * (hi - lo);
  double f1 = f(x1);
  double f2 = f(x2);
  for (int it = 0; it < 60 && hi - lo > 1e-8 * std::max(std::fabs(lo), std::fabs(hi)); ++it) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - r * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + r * (hi - lo);
      f2 = f(x2);
    }
  }
  for (double x : {x1, x2}) {
    const double fx = (x == x1) ? f1 : f2;
    if (fx < best_f) {
      best_f = fx;
      best_x = x;
    }
  }
  *fmin = best_f;
  return best_x;
}

// Root of an increasing g on [lo, hi] with g(lo) <= 0 <= g(hi): regula falsi with the Illinois modification
// (superlinear), stopped when the bracket is below 1e-13 of hi.
double root_increasing(const std::function<double(double)>& g, double lo, double hi) {
  double glo = g(lo);
  double ghi = g(hi);
  if (glo == 0) return lo;
  if (ghi == 0) return hi;
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    double x = (lo * ghi - hi * glo) / (ghi - glo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double gx = g(x);
    if (gx == 0) return x;
    if (gx < 0) {
      lo = x;
      glo = gx;
      if (side == -1) ghi *= 0.5;
      side = -1;
    } else {
      hi = x;
      ghi = gx;
      if (side == 1) glo *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (lo + hi);
}

struct Timeline {
  std::vector<double> ignition_s, burnout_s;  // per group
  double core_burnout_s = 0;
  double last_booster_burnout_s = 0;
};

Timeline timeline(const ParallelVehicle& v, double mp_core, const std::vector<double>& mp_b) {
  Timeline t;
  t.core_burnout_s = mp_core / v.core_mass_flow_kg_s;
  for (std::size_t g = 0; g < v.boosters.size(); ++g) {
    const double t0 = v.boosters[g].lit_by < 0 ? 0.0 : t.burnout_s[v.boosters[g].lit_by];
    t.ignition_s.push_back(t0);
    t.burnout_s.push_back(t0 + mp_b[g] / v.boosters[g].mass_flow_kg_s);
    t.last_booster_burnout_s = std::max(t.last_booster_burnout_s, t.burnout_s.back());
  }
  return t;
}

// Flies the lower block ideally (no gravity, no drag): constant mass flows, segments between events.
struct BlockFlight {
  double delta_v_m_s = kNaN;
  double initial_mass_kg = 0;
  double core_burnout_mass_kg = 0;
  std::vector<double> group_delta_v_m_s, group_ignition_mass_kg;
};

BlockFlight fly_block(const ParallelVehicle& v, double mp_core, const std::vector<double>& mp_b, double above,
                      double fairing, double fairing_fraction) {
  BlockFlight out;
  const std::size_t G = v.boosters.size();
  const Timeline t = timeline(v, mp_core, mp_b);
  if (t.last_booster_burnout_s > t.core_burnout_s * (1 + 1e-12)) return out;  // a group outlives the core
  const StageSpec& core = v.stages[0];
  double m = above + fairing + mp_core / (1 - core.structural_fraction);
  for (std::size_t g = 0; g < G; ++g) m += mp_b[g] / (1 - v.boosters[g].structural_fraction);
  out.initial_mass_kg = m;
  out.group_delta_v_m_s.assign(G, 0.0);
  out.group_ignition_mass_kg.assign(G, 0.0);
  std::vector<double> events = {t.core_burnout_s};
  for (std::size_t g = 0; g < G; ++g) events.push_back(t.burnout_s[g]);
  const double t_fairing = fairing > 0 ? fairing_fraction * t.core_burnout_s : -1.0;
  if (fairing > 0) events.push_back(t_fairing);
  std::sort(events.begin(), events.end());
  std::vector<bool> dropped(G, false), lit(G, false);
  bool fairing_on = fairing > 0;
  double now = 0;
  double dv = 0;
  for (double te : events) {
    for (std::size_t g = 0; g < G; ++g)
      if (!lit[g] && t.ignition_s[g] <= now) {
        lit[g] = true;
        out.group_ignition_mass_kg[g] = m;
      }
    const double dt = std::max(0.0, std::min(te, t.core_burnout_s) - now);
    if (dt > 0) {
      double mdot = v.core_mass_flow_kg_s;
      double thrust = mdot * core.exhaust_velocity_m_s;
      for (std::size_t g = 0; g < G; ++g)
        if (lit[g] && !dropped[g] && now < t.burnout_s[g]) {
          mdot += v.boosters[g].mass_flow_kg_s;
          thrust += v.boosters[g].mass_flow_kg_s * v.boosters[g].exhaust_velocity_m_s;
        }
      const double m_end = m - mdot * dt;
      const double ddv = (thrust / mdot) * std::log(m / m_end);
      dv += ddv;
      for (std::size_t g = 0; g < G; ++g)
        if (lit[g] && !dropped[g] && now < t.burnout_s[g]) out.group_delta_v_m_s[g] += ddv;
      m = m_end;
      now += dt;
    }
    for (std::size_t g = 0; g < G; ++g)
      if (!dropped[g] && lit[g] && t.burnout_s[g] <= now * (1 + 1e-15) + 1e-300) {
        dropped[g] = true;
        m -= mp_b[g] * v.boosters[g].structural_fraction / (1 - v.boosters[g].structural_fraction);
      }
    if (fairing_on && t_fairing <= now) {
      fairing_on = false;
      m -= fairing;
    }
  }
  out.core_burnout_mass_kg = m;
  out.delta_v_m_s = dv;
  return out;
}

// The core propellant that gives the block its increment `dv` with the given boosters (+inf: none does).
double core_propellant_for(const ParallelVehicle& v, const std::vector<double>& mp_b, double above, double F,
                           double phi, double dv) {
  const Timeline t0 = timeline(v, 0.0, mp_b);
  const double lo = t0.last_booster_burnout_s * v.core_mass_flow_kg_s;
  auto g = [&](double mp) { return fly_block(v, mp, mp_b, above, F, phi).delta_v_m_s - dv; };
  const double g_lo = g(lo);
  if (!(g_lo <= 0)) return (g_lo > 0) ? kInf : kInf;  // the boosters alone give more than dv
  double hi = std::max(2 * lo, above + F);
  for (int i = 0; i < 80 && !(g(hi) >= 0); ++i) hi *= 2;
  if (!(g(hi) >= 0)) return kInf;
  return root_increasing(g, lo, hi);
}

struct BlockSizing {
  double mass_kg = kInf;  // block initial mass
  double mp_core = 0;
  std::vector<double> mp_boosters;
};

BlockSizing block_mass(const ParallelVehicle& v, const std::vector<double>& mp_b, double above, double F, double phi,
                       double dv) {
  BlockSizing s;
  s.mp_boosters = mp_b;
  s.mp_core = core_propellant_for(v, mp_b, above, F, phi, dv);
  if (std::isfinite(s.mp_core)) s.mass_kg = fly_block(v, s.mp_core, mp_b, above, F, phi).initial_mass_kg;
  return s;
}

// The lightest lower block for `dv`: cyclic coordinate search over the groups' propellant masses. The first
// pass searches each group over its whole feasible range; later passes search a bracket of four times the
// group's last step around it, and each pass ends with a line search along the pass's displacement (the
// coordinate search alone zigzags along the valley of two coupled groups: 40 full passes took ~20 s for Delta II).
BlockSizing best_block(const ParallelVehicle& v, double above, double F, double phi, double dv) {
  const std::size_t G = v.boosters.size();
  std::vector<double> mp(G, 0.0);
  int free_groups = 0;
  for (std::size_t g = 0; g < G; ++g) {
    const bool held = v.boosters[g].fixed_propellant_kg >= 0;
    if (held) mp[g] = v.boosters[g].fixed_propellant_kg;
    free_groups += held ? 0 : 1;
  }
  BlockSizing best = block_mass(v, mp, above, F, phi, dv);
  if (free_groups == 0 || !std::isfinite(best.mass_kg)) return best;
  std::vector<double> last_step(G, 0.0);
  for (int pass = 0; pass < (free_groups == 1 ? 1 : 40); ++pass) {
    const double before = best.mass_kg;
    const std::vector<double> start = mp;
    for (std::size_t g = 0; g < G; ++g) {
      if (v.boosters[g].fixed_propellant_kg >= 0) continue;
      auto f = [&](double x) {
        std::vector<double> trial = mp;
        trial[g] = x;
        return block_mass(v, trial, above, F, phi, dv).mass_kg;
      };
      double lo = 0.0;
      double hi = 0.05 * best.mass_kg;
      if (pass == 0) {
        for (int i = 0; i < 60 && std::isfinite(f(hi)); ++i) hi *= 2;  // the largest feasible propellant, by doubling
      } else {
        const double d = std::max(4 * std::fabs(last_step[g]), 1e-7 * best.mass_kg);
        lo = std::max(0.0, mp[g] - d);
        hi = mp[g] + d;
      }
      double fmin = kInf;
      const double x = scan_golden_min(f, lo, hi, &fmin);
      last_step[g] = 0;
      if (fmin < best.mass_kg) {
        last_step[g] = x - mp[g];
        mp[g] = x;
        best = block_mass(v, mp, above, F, phi, dv);
      }
    }
    if (free_groups > 1) {  // along the pass's displacement: mp(t) = start + t (mp - start), t in [0, t_max]
      std::vector<double> d(G);
      double t_max = 4.0;
      for (std::size_t g = 0; g < G; ++g) {
        d[g] = mp[g] - start[g];
        if (d[g] < 0) t_max = std::min(t_max, start[g] / -d[g]);
      }
      auto along = [&](double t) {
        std::vector<double> trial(G);
        for (std::size_t g = 0; g < G; ++g) trial[g] = std::max(0.0, start[g] + t * d[g]);
        return trial;
      };
      double fmin = kInf;
      const double t = scan_golden_min([&](double tt) { return block_mass(v, along(tt), above, F, phi, dv).mass_kg; }, 0.0,
                                       t_max, &fmin);
      if (fmin < best.mass_kg) {
        const std::vector<double> moved = along(t);
        for (std::size_t g = 0; g < G; ++g) last_step[g] = moved[g] - start[g];
        mp = moved;
        best = block_mass(v, mp, above, F, phi, dv);
      }
    }
    if (before - best.mass_kg <= 1e-10 * before) break;
  }
  return best;
}

struct Split {
  std::vector<StageSpec> upper;
  FairingSpec upper_fairing{};
  bool upper_has_fairing = false;
  double core_fairing = 0;
  double core_fairing_fraction = 1;
};

Split split(const ParallelVehicle& v, const FairingSpec* fairing) {
  Split s;
  s.upper.assign(v.stages.begin() + 1, v.stages.end());
  if (fairing != nullptr && fairing->mass_kg > 0) {
    if (fairing->stage_index == 0) {
      s.core_fairing = fairing->mass_kg;
      s.core_fairing_fraction = fairing->jettison_fraction_of_stage_propellant;
    } else {
      s.upper_fairing = *fairing;
      s.upper_fairing.stage_index -= 1;
      s.upper_has_fairing = true;
    }
  }
  return s;
}

ParallelStagingResult assemble(const ParallelVehicle& v, const Split& sp, const StagingResult* upper, double payload,
                               const BlockSizing& b) {
  const BlockFlight fl = fly_block(v, b.mp_core, b.mp_boosters, upper ? upper->liftoff_mass_kg : payload,
                                   sp.core_fairing, sp.core_fairing_fraction);
  ParallelStagingResult r;
  StagingResult& s = r.serial;
  s.lagrange_multiplier_m_s = kNaN;
  s.payload_mass_kg = payload;
  const StageSpec& core = v.stages[0];
  StageSizing c;
  c.name = core.name;
  c.delta_v_m_s = fl.delta_v_m_s;
  c.mass_ratio = fl.initial_mass_kg / fl.core_burnout_mass_kg;
  c.propellant_mass_kg = b.mp_core;
  c.structural_mass_kg = b.mp_core * core.structural_fraction / (1 - core.structural_fraction);
  c.initial_mass_kg = fl.initial_mass_kg;
  const double S = c.propellant_mass_kg + c.structural_mass_kg;
  const double lifted = (upper ? upper->liftoff_mass_kg : payload) + sp.core_fairing;
  c.payload_ratio = S > 0 ? lifted / S : kInf;
  s.stages.push_back(c);
  s.total_delta_v_m_s = c.delta_v_m_s;
  if (upper) {
    for (const auto& st : upper->stages) s.stages.push_back(st);
    s.total_delta_v_m_s += upper->total_delta_v_m_s;
  }
  s.liftoff_mass_kg = fl.initial_mass_kg;
  for (std::size_t g = 0; g < v.boosters.size(); ++g) {
    StageSizing bs;
    const BoosterSpec& spec = v.boosters[g];
    bs.name = spec.name;
    bs.delta_v_m_s = fl.group_delta_v_m_s[g];
    bs.mass_ratio = kNaN;
    bs.propellant_mass_kg = b.mp_boosters[g];
    bs.structural_mass_kg = b.mp_boosters[g] * spec.structural_fraction / (1 - spec.structural_fraction);
    bs.initial_mass_kg = fl.group_ignition_mass_kg[g];
    bs.payload_ratio = kNaN;
    r.boosters.push_back(bs);
  }
  for (const BoosterSpec& spec : v.boosters)
    if (spec.fixed_propellant_kg >= 0) r.held_groups.push_back(spec.name);
  const Timeline t = timeline(v, b.mp_core, b.mp_boosters);
  r.core_propellant_at_last_separation_kg = b.mp_core - v.core_mass_flow_kg_s * t.last_booster_burnout_s;
  return r;
}

}  // namespace

double lower_block_delta_v(const ParallelVehicle& v, double mp_core, const std::vector<double>& mp_b, double above,
                           double F, double phi) {
  validate("lower_block_delta_v", v);
  if (mp_b.size() != v.boosters.size()) fail("lower_block_delta_v", "one propellant mass per booster group is needed");
  return fly_block(v, mp_core, mp_b, above, F, phi).delta_v_m_s;
}

ParallelStagingResult optimal_staging_parallel(const ParallelVehicle& v, double total, double payload,
                                               const FairingSpec* fairing) {
  constexpr const char* where = "optimal_staging_parallel";
  validate(where, v);
  if (!(payload > 0) || !std::isfinite(payload)) fail(where, "payload mass must be a finite value > 0");
  if (!(total > 0) || !std::isfinite(total)) fail(where, "total delta-v must be a finite value > 0");
  const Split sp = split(v, fairing);
  const FairingSpec* uf = sp.upper_has_fairing ? &sp.upper_fairing : nullptr;
  double bound_u = 0;
  for (const auto& s : sp.upper) bound_u += -s.exhaust_velocity_m_s * std::log(s.structural_fraction);
  const std::vector<double> upper_bounds =
      v.max_ignition_mass_kg.size() == v.stages.size()
          ? std::vector<double>(v.max_ignition_mass_kg.begin() + 1, v.max_ignition_mass_kg.end())
          : std::vector<double>{};
  auto upper_for = [&](double dv_u) { return optimal_staging_bounded(sp.upper, dv_u, payload, uf, upper_bounds); };
  auto above_for = [&](double dv_u) {
    if (sp.upper.empty()) return payload;
    return upper_for(dv_u).liftoff_mass_kg;
  };
  auto mass_for = [&](double dv_u) {
    if (dv_u >= bound_u && !sp.upper.empty()) return kInf;
    try {
      return best_block(v, above_for(dv_u), sp.core_fairing, sp.core_fairing_fraction, total - dv_u).mass_kg;
    } catch (const std::invalid_argument&) {
      return kInf;  // the stages above cannot meet their ignition-mass bounds with dv_u
    }
  };
  double dv_u = 0;
  if (!sp.upper.empty()) {
    double fmin = kInf;
    dv_u = scan_golden_min(mass_for, 0.0, std::min(total, bound_u * (1 - 1e-9)), &fmin);
    if (!std::isfinite(fmin))
      fail(where, "total delta-v " + std::to_string(total) + " m/s cannot be reached by the core, its boosters and the stages above");
  }
  const BlockSizing b = best_block(v, above_for(dv_u), sp.core_fairing, sp.core_fairing_fraction, total - dv_u);
  if (!std::isfinite(b.mass_kg))
    fail(where, "total delta-v " + std::to_string(total) + " m/s cannot be reached by the core and its boosters");
  if (sp.upper.empty()) return assemble(v, sp, nullptr, payload, b);
  const StagingResult upper = upper_for(dv_u);
  ParallelStagingResult r = assemble(v, sp, &upper, payload, b);
  // Held at a bound: inside the upper P_S, or by the scan over dv_U ending at the bound of the stage above the core.
  for (std::size_t k = 1; k < r.serial.stages.size(); ++k) {
    const bool inside = std::find(upper.active_ignition_bounds.begin(), upper.active_ignition_bounds.end(),
                                  static_cast<int>(k) - 1) != upper.active_ignition_bounds.end();
    const bool at_scan_end = k == 1 && !upper_bounds.empty() &&
                             r.serial.stages[k].initial_mass_kg >= upper_bounds[0] * (1 - 1e-6);
    if (inside || at_scan_end) r.serial.active_ignition_bounds.push_back(static_cast<int>(k));
  }
  return r;
}

ParallelStagingResult size_parallel_for_stage_delta_v(const ParallelVehicle& v, const std::vector<double>& dv,
                                                      double payload, const FairingSpec* fairing) {
  constexpr const char* where = "size_parallel_for_stage_delta_v";
  validate(where, v);
  if (dv.size() != v.stages.size()) fail(where, "one delta-v per stage is needed");
  if (!(dv[0] > 0) || !std::isfinite(dv[0])) fail(where, "the core's delta-v must be a finite value > 0");
  const Split sp = split(v, fairing);
  const FairingSpec* uf = sp.upper_has_fairing ? &sp.upper_fairing : nullptr;
  StagingResult upper;
  double above = payload;
  if (!sp.upper.empty()) {
    upper = size_for_stage_delta_v(sp.upper, std::vector<double>(dv.begin() + 1, dv.end()), payload, uf);
    above = upper.liftoff_mass_kg;
  }
  const BlockSizing b = best_block(v, above, sp.core_fairing, sp.core_fairing_fraction, dv[0]);
  if (!std::isfinite(b.mass_kg))
    fail(where, "stage '" + v.stages[0].name + "' with its boosters cannot deliver " + std::to_string(dv[0]) + " m/s");
  return assemble(v, sp, sp.upper.empty() ? nullptr : &upper, payload, b);
}

}  // namespace liftoff::staging

#include "liftoff/sequential/mission_staging.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace liftoff::sequential {
namespace {

bool burns(const mission::Phase& ph, int e) { return std::find(ph.burning.begin(), ph.burning.end(), e) != ph.burning.end(); }

double nominal_propellant(const Mission& m, int e) {
  const auto& el = m.vehicle.elements[e];
  return el.count * el.propellant_mass_kg(el.structural_mass_kg);
}

staging::ParallelStagingResult from_serial(staging::StagingResult r) {
  staging::ParallelStagingResult p;
  p.serial = std::move(r);
  return p;
}

// The jettison fraction depends on the sized propellant of the fairing stage: iterate to consistency.
template <class Sizer>
staging::ParallelStagingResult consistent_sizing(const Mission& m, Sizer&& size) {
  const FairingBooking b = fairing_booking(m);
  if (!b.present) return size(nullptr);
  // Plain fixed-point iteration mp <- phi(mp) from the file's value (phi: the sized propellant for the fraction
  // booked from mp). The booking may have more than one consistent point (the dv* split moves with the
  // fraction); the plain iteration from the file's stage is the one documented and measured.
  // The booster burn times before the jettison (if any) follow the sized groups in the same iteration.
  double mp = nominal_propellant(m, b.stage_index);
  staging::ParallelStagingResult r;
  std::vector<staging::StageSizing> groups;
  // Without booster burn times in the booking the map is scalar, mp <- phi(mp): its residual r(mp) = phi(mp) - mp
  // is solved by the secant method from the first two iterates of the plain iteration, which converges to the
  // same fixed point in a few sizings instead of ~36 (each is a full P_S: 20 s of CPU for Delta II's two groups).
  const bool scalar = b.booster_burnouts.empty();
  // With boosters P_S is a numerical search whose optimum moves by ~1e-6 of m_p from one fraction to the next
  // (measured on Delta II: the plain iteration wandered at +-0.01 kg of 11,660 kg and stopped by chance after
  // ~36 sizings, or never): the fixed point is taken to 1e-5 there, to 1e-8 for serial stages (exact P_S).
  const double tol = number_of_boosters(m) > 0 ? 1e-5 : 1e-8;
  double x_prev = NAN, r_prev = NAN;
  for (int i = 0; i < 100; ++i) {
    const staging::FairingSpec f = fairing_spec(m, b, mp, groups.empty() ? nullptr : &groups);
    r = size(&f);
    const double phi = r.serial.stages[b.stage_index].propellant_mass_kg;
    bool done = std::abs(phi - mp) <= tol * std::max(1.0, mp);
    for (int g : b.booster_burnouts) {
      const double before = groups.empty() ? nominal_propellant(m, number_of_stages(m) + g) : groups[g].propellant_mass_kg;
      done = done && std::abs(r.boosters[g].propellant_mass_kg - before) <= tol * std::max(1.0, before);
    }
    groups = r.boosters;
    if (done || b.at_burnout) return r;
    const double res = phi - mp;
    double next = phi;
    if (scalar && std::isfinite(r_prev) && res != r_prev) {
      const double secant = mp - res * (mp - x_prev) / (res - r_prev);
      if (std::isfinite(secant) && secant > 0) next = secant;
    }
    x_prev = mp;
    r_prev = res;
    mp = next;
  }
  return r;
}

// The loss-free P_S has no thrust-to-weight condition: a booster group that burns beside the core at a lower
// exhaust velocity may not pay for its mass in an ideal flight, and the optimum drops it (zero propellant). The
// flight sequence needs the group (at a fixed core thrust it is what lifts the vehicle off), so a dropped group
// is held at the file's size and the sizing repeated (docs/sequential.md, "Boosters P_S drops").
bool hold_dropped_groups(const Mission& m, const staging::ParallelStagingResult& r, staging::ParallelVehicle* v) {
  bool changed = false;
  const int n = static_cast<int>(v->stages.size());
  for (std::size_t g = 0; g < v->boosters.size() && g < r.boosters.size(); ++g) {
    auto& b = v->boosters[g];
    if (b.fixed_propellant_kg < 0 && r.boosters[g].propellant_mass_kg <= 1e-6 * r.serial.liftoff_mass_kg) {
      b.fixed_propellant_kg = nominal_propellant(m, n + static_cast<int>(g));
      changed = true;
    }
  }
  return changed;
}

}  // namespace

int number_of_stages(const Mission& m) {
  int n = 0;
  for (const auto& e : m.vehicle.elements)
    if (e.kind == vehicle::ElementKind::stage) ++n;
  if (n == 0) throw std::invalid_argument(fmt::format("{}: the vehicle has no stages", m.source_file));
  return n;
}

int number_of_boosters(const Mission& m) {
  int n = 0;
  for (const auto& e : m.vehicle.elements)
    if (e.kind == vehicle::ElementKind::booster) ++n;
  return n;
}

std::vector<staging::StageSpec> stage_specs(const Mission& m) {
  const int n = number_of_stages(m);
  std::vector<staging::StageSpec> specs;
  for (int k = 0; k < n; ++k) {
    const auto& el = m.vehicle.elements[k];
    if (!(el.engine.mass_flow_kg_s > 0))
      throw std::invalid_argument(fmt::format("{}: stage '{}' has no mass flow", m.source_file, el.name));
    specs.push_back({el.name, el.engine.exhaust_velocity_m_s, el.structural_fraction});
  }
  return specs;
}

staging::ParallelVehicle parallel_vehicle(const Mission& m) {
  staging::ParallelVehicle v;
  v.stages = stage_specs(m);
  const int n = static_cast<int>(v.stages.size());
  v.core_mass_flow_kg_s = m.vehicle.elements[0].total_mass_flow_kg_s();
  int core_first = -1;
  for (std::size_t p = 0; p < m.phases.size() && core_first < 0; ++p)
    if (burns(m.phases[p], 0)) core_first = static_cast<int>(p);
  for (int e = n; e < static_cast<int>(m.vehicle.elements.size()); ++e) {
    const auto& el = m.vehicle.elements[e];
    staging::BoosterSpec b{el.name, el.engine.exhaust_velocity_m_s, el.structural_fraction, el.total_mass_flow_kg_s(), -1};
    int first = -1;
    for (std::size_t p = 0; p < m.phases.size(); ++p) {
      if (!burns(m.phases[p], e)) continue;
      if (first < 0) first = static_cast<int>(p);
      if (!burns(m.phases[p], 0))
        throw std::invalid_argument(fmt::format(
            "{}: booster group '{}' burns in phase '{}' without the first stage '{}': optimal staging handles boosters "
            "burning beside the first stage only", m.source_file, el.name, m.phases[p].name, v.stages[0].name));
    }
    if (first < 0)
      throw std::invalid_argument(fmt::format("{}: booster group '{}' never burns", m.source_file, el.name));
    if (first != core_first) {
      // Lit at the separation of another group at the end of the previous phase.
      for (const auto& ev : m.phases[first - 1].events)
        if (ev.kind == mission::EventKind::separate && ev.element >= n && ev.element < e) b.lit_by = ev.element - n;
      if (b.lit_by < 0)
        throw std::invalid_argument(fmt::format(
            "{}: booster group '{}' is lit in phase '{}', neither at lift-off with the first stage nor at the separation "
            "of an earlier-listed booster group: optimal staging does not handle that ignition", m.source_file, el.name,
            m.phases[first].name));
    }
    v.boosters.push_back(b);
  }
  return v;
}

FairingBooking fairing_booking(const Mission& m) {
  FairingBooking b;
  if (!m.vehicle.fairing || m.vehicle.fairing->mass_kg <= 0) return b;
  const int n = number_of_stages(m);
  b.present = true;
  b.mass_kg = m.vehicle.fairing->mass_kg;
  int pj = -1;
  for (std::size_t p = 0; p < m.phases.size() && pj < 0; ++p)
    for (const auto& ev : m.phases[p].events)
      if (ev.kind == mission::EventKind::jettison_fairing) pj = int(p);
  if (pj < 0) {  // never dropped: carried to the end, i.e. part of the top stage's final mass
    b.stage_index = n - 1;
    b.at_burnout = true;
    return b;
  }
  int stage = -1;
  for (int e : m.phases[pj].burning)
    if (e < n) stage = std::max(stage, e);
  if (stage < 0) {
    // Dropped during a coast: after the burnout of the last stage that burnt before it.
    for (int p = pj; p >= 0 && stage < 0; --p)
      for (int e : m.phases[p].burning)
        if (e < n) stage = std::max(stage, e);
    b.stage_index = stage < 0 ? 0 : stage;
    b.at_burnout = stage >= 0;
    return b;
  }
  b.stage_index = stage;
  for (int p = 0; p <= pj; ++p) {
    const auto& ph = m.phases[p];
    if (!burns(ph, stage)) continue;
    if (ph.duration_kind == mission::DurationKind::burnout) {
      const int be = ph.burnout_element >= 0 ? ph.burnout_element : ph.burning.front();
      if (be < n) {
        b.at_burnout = true;
      } else {  // a booster group's burnout: its burn time at the file's size (documented approximation)
        const auto& el = m.vehicle.elements[be];
        b.time_into_burn_s += el.burn_time_s(el.structural_mass_kg);
        b.booster_time_at_file_size_s += el.burn_time_s(el.structural_mass_kg);
        b.booster_burnouts.push_back(be - n);
      }
    } else {
      b.time_into_burn_s += ph.duration_s;  // fixed, or the initial guess of a free phase
    }
  }
  return b;
}

double ideal_velocity_gain_m_s(const design::PosedMission& m) {
  if (!m.problem.orbit.altitude_m)
    throw std::invalid_argument(fmt::format("{}: optimize.target_orbit needs an altitude for the sequential method", m.source_file));
  const auto& e = m.earth;
  const double vf = std::sqrt(e.gm_m3_s2 / (e.equatorial_radius_m + *m.problem.orbit.altitude_m));
  const double vi = e.rotation_rad_s * e.equatorial_radius_m * std::cos(m.launch_site.latitude_rad);
  return vf - vi;
}

staging::FairingSpec fairing_spec(const Mission& m, const FairingBooking& b, double mp,
                                  const std::vector<staging::StageSizing>* boosters) {
  staging::FairingSpec f{b.mass_kg, b.stage_index, 1.0};
  if (!b.at_burnout) {
    double t = b.time_into_burn_s;
    if (boosters != nullptr && !b.booster_burnouts.empty()) {
      const int n = number_of_stages(m);
      t -= b.booster_time_at_file_size_s;
      for (int g : b.booster_burnouts)
        if (g < static_cast<int>(boosters->size()))
          t += (*boosters)[g].propellant_mass_kg / m.vehicle.elements[n + g].total_mass_flow_kg_s();
    }
    const double mdot = m.vehicle.elements[b.stage_index].total_mass_flow_kg_s();
    f.jettison_fraction_of_stage_propellant = mp > 0 ? std::clamp(t * mdot / mp, 0.0, 1.0) : 1.0;
  }
  return f;
}

std::vector<double> ignition_mass_bounds(const Mission& m) {
  const int n = number_of_stages(m);
  const FairingBooking b = fairing_booking(m);
  std::vector<double> bounds(n, std::numeric_limits<double>::infinity());
  double above = m.vehicle.payload_mass_kg;  // the file's mass at ignition of stage k, built top-down
  for (int k = n - 1; k >= 0; --k) {
    const auto& el = m.vehicle.elements[k];
    above += el.count * el.structural_mass_kg + nominal_propellant(m, k);
    if (b.present && b.stage_index == k) above += b.mass_kg;  // carried at the ignition of k and below
    if (k > 0) bounds[k] = above;
  }
  return bounds;
}

staging::ParallelStagingResult loss_free_staging(const Mission& m, double total_dv, bool thrust_to_weight) {
  const double pl = m.vehicle.payload_mass_kg;
  const std::vector<double> bounds = thrust_to_weight ? ignition_mass_bounds(m) : std::vector<double>{};
  if (number_of_boosters(m) == 0) {
    const auto specs = stage_specs(m);
    return consistent_sizing(m, [&](const staging::FairingSpec* f) {
      return from_serial(staging::optimal_staging_bounded(specs, total_dv, pl, f, bounds));
    });
  }
  auto v = parallel_vehicle(m);
  v.max_ignition_mass_kg = bounds;
  auto size = [&](const staging::FairingSpec* f) { return staging::optimal_staging_parallel(v, total_dv, pl, f); };
  auto r = consistent_sizing(m, size);
  if (hold_dropped_groups(m, r, &v)) r = consistent_sizing(m, size);
  return r;
}

staging::ParallelStagingResult size_with_losses(const Mission& m, double gain, const std::vector<double>& losses,
                                                std::vector<double>* dv_star, bool thrust_to_weight) {
  const auto specs = stage_specs(m);
  if (losses.size() != specs.size())
    throw std::invalid_argument(fmt::format("{} stage losses given for {} stages", losses.size(), specs.size()));
  const double pl = m.vehicle.payload_mass_kg;
  const bool parallel = number_of_boosters(m) > 0;
  staging::ParallelVehicle v = parallel ? parallel_vehicle(m) : staging::ParallelVehicle{};
  const std::vector<double> bounds = thrust_to_weight ? ignition_mass_bounds(m) : std::vector<double>{};
  v.max_ignition_mass_kg = bounds;
  std::vector<double> star;
  auto size = [&](const staging::FairingSpec* f) {
    const auto opt = parallel ? staging::optimal_staging_parallel(v, gain, pl, f)
                              : from_serial(staging::optimal_staging_bounded(specs, gain, pl, f, bounds));
    star.clear();
    std::vector<double> dv;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      star.push_back(opt.serial.stages[k].delta_v_m_s);
      dv.push_back(star.back() + losses[k]);
    }
    auto sized = parallel ? staging::size_parallel_for_stage_delta_v(v, dv, pl, f)
                          : from_serial(staging::size_for_stage_delta_v(specs, dv, pl, f));
    sized.serial.active_ignition_bounds = opt.serial.active_ignition_bounds;  // those of dv*
    return sized;
  };
  auto r = consistent_sizing(m, size);
  if (parallel && hold_dropped_groups(m, r, &v)) r = consistent_sizing(m, size);
  if (dv_star) *dv_star = star;
  return r;
}

void apply_sizing(const staging::ParallelStagingResult& r, Mission& m) {
  const int n = static_cast<int>(r.serial.stages.size());
  for (int k = 0; k < n; ++k) m.vehicle.elements[k].structural_mass_kg = r.serial.stages[k].structural_mass_kg;
  for (std::size_t g = 0; g < r.boosters.size(); ++g) {
    auto& el = m.vehicle.elements[n + g];
    el.structural_mass_kg = r.boosters[g].structural_mass_kg / el.count;
  }
}

}  // namespace liftoff::sequential

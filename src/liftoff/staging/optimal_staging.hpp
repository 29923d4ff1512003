#pragma once
// Optimal staging of a serial multi-stage launch vehicle (problem P_S of Ko et al., section II.A,
// eqs. 1-8) and top-down stage sizing for given stage delta-v's (the sizing step of the sequential
// method, reference README section 3). Self-contained, double precision, SI units.
// The equations, the root searches and the fairing booking are documented in docs/models/staging.md.
#include <string>
#include <vector>

namespace liftoff::staging {

// One stage as the staging problem sees it.
struct StageSpec {
  std::string name;
  double exhaust_velocity_m_s;  // c_k = v_ex,k > 0
  double structural_fraction;   // eps_k = m_s/(m_s+m_p), eq. 1, in the open interval (0,1)
};

// The sizing of one stage. Stage k's "payload" is everything it lifts: the stages above it, the
// payload and, while it is carried, the fairing.
struct StageSizing {
  std::string name;
  double delta_v_m_s;          // ideal increment of the stage (sum of c ln(m_before/m_after) over its burn)
  double mass_ratio;           // exp(delta_v/c); equals m_i/m_f (eq. 3) except for the stage that drops the fairing
  double initial_mass_kg;      // m_i,k: mass at ignition of the stage (includes the fairing while it is carried)
  double structural_mass_kg;   // m_s,k
  double propellant_mass_kg;   // m_p,k
  double payload_ratio;        // lambda_k = (m_i,k - m_s,k - m_p,k)/(m_s,k + m_p,k); +infinity for a stage with dv = 0
};

struct StagingResult {
  double lagrange_multiplier_m_s;  // K at the optimum (optimal_staging); NaN from size_for_stage_delta_v
  double liftoff_mass_kg;          // payload + fairing + all structural and propellant masses
  double payload_mass_kg;          // m_PL (without the fairing)
  double total_delta_v_m_s;        // sum of the stage delta-v's
  std::vector<StageSizing> stages; // bottom (first stage, index 0) to top
  std::vector<int> active_ignition_bounds;  // stages held at their ignition-mass bound (bounded_staging.hpp)
};

// The fairing: carried from lift-off, dropped during the burn of stage `stage_index` (0-based) once
// `jettison_fraction_of_stage_propellant` of that stage's propellant is burnt (0 = at ignition,
// 1 = at burnout). That stage's ideal increment is
//   dv = c [ln(m_i/m_a) + ln((m_a - m_fairing)/m_f)],  m_a = m_i - fraction * m_p,  m_f = m_i - m_p - m_fairing,
// where m_i includes the fairing. Stages below carry the fairing as part of their payload.
struct FairingSpec {
  double mass_kg;                              // >= 0
  int stage_index;                             // 0 <= stage_index < number of stages
  double jettison_fraction_of_stage_propellant;  // in [0,1]
};

// Loss-free optimum of P_S: minimum lift-off mass (eq. 7; the paper's "max" of the product of eq. 5 is
// a typo, see the reference README section 1) for the total ideal delta-v of eq. 8 held with equality.
// Without a fairing: the Lagrange condition sum_k c_k ln[(c_k - K)/(c_k eps_k)] = dv_total solved for K
// by a bracketed Brent root search on (0, max_k c_k (1 - eps_k)]; a stage whose c_k (1 - eps_k) <= K gets
// dv_k = 0 (the KKT condition of the bound dv_k >= 0; it only matters for small totals).
// With a fairing: the constrained minimum of the fairing-aware lift-off mass over the dv split (see
// docs/models/staging.md: exact reduction to at most two free variables, nested derivative root searches).
// Throws std::invalid_argument for invalid or infeasible inputs (see the docs).
StagingResult optimal_staging(const std::vector<StageSpec>& stages, double total_delta_v_m_s,
                              double payload_mass_kg, const FairingSpec* fairing = nullptr);

// Size the stages top-down from the payload for the given per-stage delta-v's (the sequential method's
// dv_k = dv_k* + loss_k). With a fairing, the fairing stage's propellant is found by a 1-D root search so
// that the stage delivers its dv with the fairing booked exactly as the flight drops it.
// Throws std::invalid_argument for invalid or infeasible inputs (see the docs).
StagingResult size_for_stage_delta_v(const std::vector<StageSpec>& stages,
                                     const std::vector<double>& stage_delta_v_m_s, double payload_mass_kg,
                                     const FairingSpec* fairing = nullptr);

}  // namespace liftoff::staging

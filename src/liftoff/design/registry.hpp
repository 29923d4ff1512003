#pragma once
// The names of the optimiser's choices and outcomes, one table per enum (issue 15): the
// strings of mission files, options and result files are these and no others. Files and
// options are parsed to the enum at the boundary (io, apps, python) with parse_name; result
// files write name_of. A new enum value needs one row in its table and nothing else.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace liftoff::design {

template <class E>
struct Named {
  E value;
  std::string_view name;
};

// Specialised once per enum with `static constexpr std::array<Named<E>, N> table`.
template <class E>
struct EnumNames;

template <class E>
constexpr std::string_view name_of(E value) {
  for (const auto& n : EnumNames<E>::table)
    if (n.value == value) return n.name;
  return "?";  // unreachable: every value has a row (tests/unit/test_registry.cpp)
}

template <class E>
constexpr std::optional<E> parse_name(std::string_view name) {
  for (const auto& n : EnumNames<E>::table)
    if (n.name == name) return n.value;
  return std::nullopt;
}

// Every name, in table order (e.g. for a command-line check).
template <class E>
std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const auto& n : EnumNames<E>::table) out.emplace_back(n.name);
  return out;
}

// "a, b or c": for messages naming what is allowed.
template <class E>
std::string name_list() {
  const std::vector<std::string> all = names<E>();
  std::string out;
  for (std::size_t i = 0; i < all.size(); ++i) out += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i];
  return out;
}

// The NLP solvers (design/solver_ipopt.cpp, design/solver_slsqp.cpp).
enum class Solver { ipopt, slsqp };
template <>
struct EnumNames<Solver> {
  static constexpr std::array<Named<Solver>, 2> table{{{Solver::ipopt, "ipopt"}, {Solver::slsqp, "slsqp"}}};
};

// What a solver reports (design/nlp.hpp). acceptable: IPOPT stopped at its "acceptable"
// tolerances (acceptable_tol), not the full ones. stagnated: no progress for
// SolverOptions::stagnation_iterations (design/stagnation.hpp).
enum class SolveStatus { optimal, acceptable, infeasible, iteration_limit, failed, stagnated };
template <>
struct EnumNames<SolveStatus> {
  static constexpr std::array<Named<SolveStatus>, 6> table{{{SolveStatus::optimal, "optimal"},
                                                            {SolveStatus::acceptable, "acceptable"},
                                                            {SolveStatus::infeasible, "infeasible"},
                                                            {SolveStatus::iteration_limit, "iteration_limit"},
                                                            {SolveStatus::failed, "failed"},
                                                            {SolveStatus::stagnated, "stagnated"}}};
};

enum class Objective {
  min_liftoff_mass,  // eq. 21 (minimise m_lift-off / m_PL for a given payload)
  max_payload,       // fixed vehicle: maximise the payload mass
  max_final_mass     // fixed vehicle: maximise the mass at cut-off (free cut-off time)
};
template <>
struct EnumNames<Objective> {
  static constexpr std::array<Named<Objective>, 3> table{{{Objective::min_liftoff_mass, "min_liftoff_mass"},
                                                          {Objective::max_payload, "max_payload"},
                                                          {Objective::max_final_mass, "max_final_mass"}}};
};

// How the flight becomes an NLP (docs/architecture.md, "Transcriptions").
enum class Transcription {
  single_shooting,   // one flight from lift-off; only masses, durations and angles are variables
  multiple_shooting  // the flight cut into segments whose start states are variables too
};
template <>
struct EnumNames<Transcription> {
  static constexpr std::array<Named<Transcription>, 2> table{{{Transcription::single_shooting, "single_shooting"},
                                                              {Transcription::multiple_shooting, "multiple_shooting"}}};
};

}  // namespace liftoff::design

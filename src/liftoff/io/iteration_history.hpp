#pragma once
// iterations.csv of a result folder (docs/result-json.md, "iterations.csv"): the reported solve's
// iteration history, one row per IPOPT iteration from 0, as the solver's intermediate callback gave
// it. Empty but for its header for a solver that reports no iterations (SLSQP).
#include <string>

#include "liftoff/design/nlp.hpp"

namespace liftoff::io {

std::string iterations_csv(const design::SolveResult& solve);

}  // namespace liftoff::io

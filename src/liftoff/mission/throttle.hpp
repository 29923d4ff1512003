#pragma once
// The throttle of one phase (issue 11, docs/models/throttle.md): node values at equal fractions
// j/(n-1), j = 0..n-1, of the phase (one node: constant), linear between them, each a fraction
// of the rated thrust of the phase's throttleable burning elements. No nodes: full thrust.
#include <vector>

namespace liftoff::mission {

struct Throttle {
  std::vector<double> nodes;  // [-], the initial guess when optimized
  bool given() const { return !nodes.empty(); }
  int intervals() const { return nodes.size() > 1 ? static_cast<int>(nodes.size()) - 1 : 0; }
};

}  // namespace liftoff::mission

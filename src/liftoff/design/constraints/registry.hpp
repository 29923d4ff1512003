#pragma once
// The one list of constraint families, in row order (docs/architecture.md, "How to add a
// constraint"). A new family: one file under design/constraints/, its line in registry.cpp, a test.
#include <vector>

#include "liftoff/design/constraints/family.hpp"

namespace liftoff::design {

const std::vector<const ConstraintFamily*>& constraint_families();

}  // namespace liftoff::design

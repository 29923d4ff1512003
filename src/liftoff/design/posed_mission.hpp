#pragma once
// A mission with what the optimiser is asked about it: what a mission file declares
// (io::load_mission returns one, as io::MissionFile). The layers below design see only the
// Mission part, so the physics cannot read optimiser settings; a mission without an optimize
// section has `problem.present == false` and can still be flown (simulate, dispersion).
#include "liftoff/design/problem_spec.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::design {

struct PosedMission : Mission {
  ProblemSpec problem;  // what to optimise, and the range-safety specification (problem.safety)
};

}  // namespace liftoff::design

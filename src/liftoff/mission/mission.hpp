#pragma once
// A mission: where and what flies, and in which order. Built by the mission-file
// loader (io/mission_file) or directly from C++/Python. What the optimiser is asked about it
// (objective, target, limits, range safety) is not here: design::PosedMission adds it.
#include <string>
#include <vector>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/earth/earth_model.hpp"
#include "liftoff/mission/phase.hpp"
#include "liftoff/vehicle/vehicle.hpp"

namespace liftoff {

struct LaunchSite {
  double latitude_rad = 0.0;   // geodetic [rad]
  double longitude_rad = 0.0;  // [rad]
  double altitude_m = 0.0;     // above the ellipsoid [m]
};

struct IntegrationSettings {
  double max_step_atmosphere_s = 0.5;  // fixed RK4 step bound while the stage-1 phases fly [s]
  double max_step_vacuum_s = 5.0;      // fixed RK4 step bound above [s]
  double output_step_s = 1.0;          // output rows of the adaptive re-flight [s]
};

struct Mission {
  std::string name;
  std::string source_file;  // for messages
  std::string source_sha256;  // SHA-256 of the file as read (io/provenance), "" if built in code
  earth::EarthModel earth;
  atmosphere::AtmosphereSettings atmosphere_settings;
  LaunchSite launch_site;
  vehicle::Vehicle vehicle;
  std::vector<mission::Phase> phases;
  IntegrationSettings integration;
};

}  // namespace liftoff

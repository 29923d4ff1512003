#include "liftoff/safety/range_constraints.hpp"

#include "liftoff/earth/constants.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::safety {

std::vector<MarginRecord> check_range_safety(const flight::FlightResult<double>& fr, const Mission& m, const SafetySpec& safety,
                                             double tolerance_m) {
  const double R = m.earth.equatorial_radius_m;
  std::vector<MarginRecord> out;
  for (const DropZone& dz : safety.drop_zones) {
    MarginRecord rec;
    rec.what = "drop zone of " + dz.object;
    rec.margin_m = kNoImpactZoneMargin_rad * R;
    for (const auto& ev : fr.events) {
      if (ev.object != dz.object) continue;
      const auto& s = ev.state;
      const auto iip = outputs::impact_point_of(s.r_eci, s.v_eci, s.time_s, m.earth);
      rec.time_s = s.time_s;
      rec.samples_checked = 1;
      if (iip) {
        rec.margin_m = zone_margin_rad(*iip, dz.zone) * R;
        rec.latitude_deg = iip->latitude_rad / constants::deg;
        rec.longitude_deg = iip->longitude_rad / constants::deg;
      }
    }
    rec.holds = rec.samples_checked == 1 && rec.margin_m >= -tolerance_m;
    rec.samples_violating = rec.holds ? 0 : 1;
    out.push_back(rec);
  }
  for (const KeepOut& k : safety.keep_out) {
    MarginRecord rec;
    rec.what = "keep-out " + k.zone.name;
    rec.margin_m = kNoImpactKeepOutMargin_rad * R;
    for (const auto& s : fr.samples) {
      if (!applies_to(k, s.phase)) continue;
      ++rec.samples_checked;
      const auto iip = outputs::impact_point_of(s.r_eci, s.v_eci, s.time_s, m.earth);
      if (!iip) continue;
      const double margin = keep_out_margin_rad(*iip, k, R) * R;
      if (margin < -tolerance_m) ++rec.samples_violating;
      if (margin < rec.margin_m) {
        rec.margin_m = margin;
        rec.time_s = s.time_s;
        rec.latitude_deg = iip->latitude_rad / constants::deg;
        rec.longitude_deg = iip->longitude_rad / constants::deg;
      }
    }
    rec.holds = rec.samples_violating == 0;
    out.push_back(rec);
  }
  return out;
}

}  // namespace liftoff::safety

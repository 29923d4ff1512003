#include "liftoff/io/flight_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "liftoff/io/output_dir.hpp"
#include "liftoff/io/provenance.hpp"
#include "liftoff/outputs/flight_status.hpp"
#include "liftoff/outputs/plane_change.hpp"

namespace liftoff::io {
namespace {

constexpr double kDeg = constants::deg;

nlohmann::json losses_json(const flight::Losses<double>& l) {
  return {{"gravity", l.gravity_m_s}, {"drag", l.drag_m_s}, {"pressure", l.pressure_m_s},
          {"tvc", l.tvc_m_s}, {"total", l.total_m_s()}};
}

nlohmann::json iip_json(const std::optional<outputs::ImpactPoint<double>>& iip) {
  if (!iip) return nullptr;
  return {{"latitude_deg", iip->latitude_rad / kDeg}, {"longitude_deg", iip->longitude_rad / kDeg},
          {"time_to_impact_s", iip->time_to_impact_s}};
}

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json state_json(const flight::StateRecord<double>& s, const Mission& m) {
  flight::StepSample<double> smp;
  smp.time_s = s.time_s;
  smp.r_eci = s.r_eci;
  smp.v_eci = s.v_eci;
  smp.mass_kg = s.mass_kg;
  const auto f = outputs::flight_status(smp, m);
  return {{"time_s", s.time_s}, {"altitude_m", f.altitude_m}, {"latitude_deg", f.latitude_rad / kDeg},
          {"longitude_deg", f.longitude_rad / kDeg}, {"inertial_speed_m_s", f.inertial_speed_m_s},
          {"relative_speed_m_s", f.relative_speed_m_s}, {"flight_path_angle_deg", f.flight_path_angle_rad / kDeg},
          {"mass_kg", s.mass_kg}, {"iip", iip_json(f.iip)}};
}

// Where the orbit plane turned (outputs/plane_change.hpp, docs/result-json.md "plane_change").
nlohmann::json plane_change_json(const flight::FlightResult<double>& fr, const Mission& m) {
  const auto rep = outputs::plane_change_report(fr, m);
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& p : rep.phases)
    phases.push_back({{"name", p.phase}, {"plane_change_deg", p.plane_change_rad / kDeg},
                      {"inclination_start_deg", p.inclination_start_rad / kDeg}, {"inclination_end_deg", p.inclination_end_rad / kDeg},
                      {"out_of_plane_delta_v_m_s", p.out_of_plane_delta_v_m_s}, {"cost_m_s", p.cost_m_s}, {"cost_share", p.cost_share}});
  return {{"launch_geocentric_latitude_deg", rep.launch_geocentric_latitude_rad / kDeg}, {"needed_deg", rep.needed_rad / kDeg},
          {"cost_m_s", rep.cost_m_s}, {"textbook_apogee_delta_v_m_s", finite_or_null(rep.textbook_apogee_delta_v_m_s)},
          {"phases", phases}};
}

}  // namespace

FlightReport flight_report(const flight::FlightResult<double>& fr, const Mission& m,
                           const flight::FlightInputs<double>& in) {
  FlightReport r;
  r.liftoff_mass_kg = fr.liftoff_mass_kg;
  r.payload_mass_kg = in.payload_mass_kg;
  r.vf_minus_vi_m_s = fr.final.v_eci.norm() - fr.initial.v_eci.norm();
  r.delta_v_loss_m_s = fr.final.losses.total_m_s();
  for (const auto& s : fr.samples) {
    if (s.dynamic_pressure_Pa > r.max_dynamic_pressure_Pa) {
      r.max_dynamic_pressure_Pa = s.dynamic_pressure_Pa;
      r.max_dynamic_pressure_time_s = s.time_s;
    }
    r.max_axial_acceleration_m_s2 = std::max(r.max_axial_acceleration_m_s2, s.axial_acceleration_m_s2);
  }
  for (std::size_t e = 0; e < m.vehicle.elements.size(); ++e) {
    const auto& el = m.vehicle.elements[e];
    StageReport st;
    st.name = el.name;
    st.structural_mass_kg = in.structural_mass_kg[e] * el.count;
    st.propellant_mass_kg = el.propellant_mass_kg(in.structural_mass_kg[e]) * el.count;
    for (std::size_t p = 0; p < fr.phases.size(); ++p) {
      const auto& pr = fr.phases[p];
      const auto& burning = m.phases[p].burning;
      if (std::find(burning.begin(), burning.end(), int(e)) != burning.end()) st.burn_time_s += pr.duration_s;
      if (pr.stage_of_record == int(e)) {
        st.delta_v_m_s += pr.ideal_delta_v_m_s;
        st.losses += pr.end.losses - pr.start.losses;
      }
    }
    r.stages.push_back(st);
  }
  return r;
}

nlohmann::json flight_json(const flight::FlightResult<double>& fr, const Mission& m,
                           const flight::FlightInputs<double>& in) {
  const FlightReport rep = flight_report(fr, m, in);
  nlohmann::json j;
  j["mission"] = m.name;
  j["flight_status"] = fr.status == flight::FlightStatus::completed ? "completed"
                       : fr.status == flight::FlightStatus::ground_impact ? "ground_impact" : "invalid";
  if (!fr.message.empty()) j["flight_message"] = fr.message;
  j["liftoff_mass_kg"] = rep.liftoff_mass_kg;
  j["payload_mass_kg"] = rep.payload_mass_kg;
  j["vf_minus_vi_m_s"] = rep.vf_minus_vi_m_s;
  j["delta_v_loss_m_s"] = rep.delta_v_loss_m_s;
  j["max_dynamic_pressure_Pa"] = rep.max_dynamic_pressure_Pa;
  j["max_dynamic_pressure_time_s"] = rep.max_dynamic_pressure_time_s;
  j["max_axial_acceleration_m_s2"] = rep.max_axial_acceleration_m_s2;
  j["stages"] = nlohmann::json::array();
  for (const auto& s : rep.stages)
    j["stages"].push_back({{"name", s.name}, {"structural_mass_kg", s.structural_mass_kg},
                           {"propellant_mass_kg", s.propellant_mass_kg}, {"delta_v_m_s", s.delta_v_m_s},
                           {"burn_time_s", s.burn_time_s}, {"losses_m_s", losses_json(s.losses)}});
  j["losses_m_s"] = losses_json(fr.final.losses);
  j["phases"] = nlohmann::json::array();
  for (const auto& p : fr.phases)
    j["phases"].push_back({{"name", p.name}, {"start_s", p.start.time_s}, {"end_s", p.end.time_s},
                           {"duration_s", p.duration_s}, {"ideal_delta_v_m_s", p.ideal_delta_v_m_s},
                           {"pitch_end_deg", p.pitch_end_rad / kDeg},
                           {"yaw_end_deg", p.yaw_defined ? nlohmann::json(p.yaw_end_rad / kDeg) : nlohmann::json(nullptr)}});
  j["plane_change"] = plane_change_json(fr, m);
  j["events"] = nlohmann::json::array();
  j["impact_points"] = nlohmann::json::array();
  for (const auto& e : fr.events) {
    nlohmann::json ev = state_json(e.state, m);
    ev["event"] = e.is_fairing ? "jettison" : "separate";
    ev["object"] = e.object;
    ev["dropped_mass_kg"] = e.dropped_mass_kg;
    j["events"].push_back(ev);
    const auto iip = outputs::impact_point_of(e.state.r_eci, e.state.v_eci, e.state.time_s, m.earth);
    nlohmann::json ip = {{"object", e.object}, {"separation_time_s", e.state.time_s}};
    if (iip) {
      ip["latitude_deg"] = iip->latitude_rad / kDeg;
      ip["longitude_deg"] = iip->longitude_rad / kDeg;
      ip["time_s"] = e.state.time_s + iip->time_to_impact_s;
      ip["time_to_impact_s"] = iip->time_to_impact_s;
    } else {
      ip["latitude_deg"] = nullptr;  // it does not come down (orbital)
      ip["longitude_deg"] = nullptr;
      ip["time_s"] = nullptr;
    }
    j["impact_points"].push_back(ip);
  }
  const auto& f = fr.final;
  flight::StepSample<double> smp;
  smp.time_s = f.time_s;
  smp.r_eci = f.r_eci;
  smp.v_eci = f.v_eci;
  const auto st = outputs::flight_status(smp, m);
  const auto& el = st.elements;
  const double a = m.earth.equatorial_radius_m;
  j["final_orbit"] = {{"time_s", f.time_s}, {"altitude_m", st.altitude_m},
                      {"flight_path_angle_deg", st.flight_path_angle_rad / kDeg},
                      {"inertial_speed_m_s", st.inertial_speed_m_s},
                      {"inclination_deg", el.inclination_rad / kDeg},
                      {"semi_major_axis_m", finite_or_null(el.semi_major_axis_m)},
                      {"eccentricity", el.eccentricity},
                      {"raan_deg", el.raan_defined ? nlohmann::json(el.raan_rad / kDeg) : nlohmann::json(nullptr)},
                      {"argument_of_perigee_deg", el.argument_of_perigee_defined ? nlohmann::json(el.argument_of_perigee_rad / kDeg) : nlohmann::json(nullptr)},
                      {"true_anomaly_deg", el.true_anomaly_rad / kDeg},
                      {"perigee_altitude_m", el.perigee_radius_m - a},
                      {"apogee_altitude_m", finite_or_null(el.apogee_radius_m - a)},
                      {"latitude_deg", st.latitude_rad / kDeg}, {"longitude_deg", st.longitude_rad / kDeg},
                      {"mass_kg", f.mass_kg}};
  add_provenance(j, m, std::nullopt);  // schema_version, program, mission_file (io/provenance)
  return j;
}

std::string trajectory_csv(const flight::FlightResult<double>& fr, const Mission& m) {
  std::string out =
      "time_s,phase,altitude_m,latitude_deg,longitude_deg,inertial_speed_m_s,relative_speed_m_s,"
      "dynamic_pressure_Pa,mach,flight_path_angle_deg,relative_flight_path_angle_deg,azimuth_deg,"
      "alpha_deg,sideslip_deg,pitch_deg,yaw_deg,thrust_N,drag_N,mass_kg,axial_acceleration_m_s2,"
      "loss_gravity_m_s,loss_drag_m_s,loss_pressure_m_s,loss_tvc_m_s,iip_latitude_deg,iip_longitude_deg,"
      "iip_time_to_go_s,semi_major_axis_m,eccentricity,inclination_deg,raan_deg,argument_of_perigee_deg,"
      "true_anomaly_deg,perigee_altitude_m,apogee_altitude_m,x_eci_m,y_eci_m,z_eci_m,vx_eci_m_s,vy_eci_m_s,vz_eci_m_s,"
      "throttle,phase_name\n";
  // The phase's name beside its index (last column, quoted as CSV when it holds a comma or quote).
  std::vector<std::string> phase_names;
  for (const auto& ph : m.phases) {
    std::string q = ph.name;
    if (q.find_first_of(",\"\n") != std::string::npos) {
      std::string e = "\"";
      for (char c : q) e += c == '"' ? std::string("\"\"") : std::string(1, c);
      q = e + "\"";
    }
    phase_names.push_back(q);
  }
  const double a = m.earth.equatorial_radius_m;
  auto num = [](double x) { return std::isfinite(x) ? fmt::format("{:.10g}", x) : std::string(); };
  for (const auto& s : fr.samples) {
    const auto f = outputs::flight_status(s, m);
    const auto& el = f.elements;
    out += fmt::format("{:.6f},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},",
                       f.time_s, f.phase, num(f.altitude_m), num(f.latitude_rad / kDeg), num(f.longitude_rad / kDeg),
                       num(f.inertial_speed_m_s), num(f.relative_speed_m_s), num(f.dynamic_pressure_Pa), num(f.mach),
                       num(f.flight_path_angle_rad / kDeg), num(f.relative_flight_path_angle_rad / kDeg),
                       num(f.azimuth_rad / kDeg), num(f.alpha_rad / kDeg), num(f.sideslip_rad / kDeg),
                       num(f.pitch_rad / kDeg), num(f.yaw_rad / kDeg), num(f.thrust_N), num(f.drag_N), num(f.mass_kg),
                       num(f.axial_acceleration_m_s2), num(f.losses.gravity_m_s), num(f.losses.drag_m_s),
                       num(f.losses.pressure_m_s), num(f.losses.tvc_m_s));
    if (f.iip)
      out += fmt::format("{},{},{},", num(f.iip->latitude_rad / kDeg), num(f.iip->longitude_rad / kDeg), num(f.iip->time_to_impact_s));
    else
      out += ",,,";
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},", num(el.semi_major_axis_m), num(el.eccentricity),
                       num(el.inclination_rad / kDeg), el.raan_defined ? num(el.raan_rad / kDeg) : "",
                       el.argument_of_perigee_defined ? num(el.argument_of_perigee_rad / kDeg) : "",
                       num(el.true_anomaly_rad / kDeg), num(el.perigee_radius_m - a), num(el.apogee_radius_m - a),
                       num(f.r_eci.x()), num(f.r_eci.y()), num(f.r_eci.z()), num(f.v_eci.x()), num(f.v_eci.y()), num(f.v_eci.z()));
    out += fmt::format("{},", num(s.throttle));  // docs/models/throttle.md (1: full thrust)
    out += (f.phase >= 0 && f.phase < static_cast<int>(phase_names.size()) ? phase_names[f.phase] : std::string()) + "\n";
  }
  return out;
}

void ensure_finite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::runtime_error(fmt::format("internal error: non-finite value at '{}' refused in a result file", path));
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) ensure_finite(it.value(), path.empty() ? it.key() : path + "." + it.key());
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) ensure_finite(j[i], fmt::format("{}[{}]", path, i));
}

void write_outputs(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  OutputDir out(dir);
  out.publish(files);
}

}  // namespace liftoff::io

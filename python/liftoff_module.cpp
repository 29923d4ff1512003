// _liftoff: the Python bindings of the liftoff library (pybind11). The pure-Python package
// `liftoff` (python/liftoff/__init__.py) re-exports these functions; see docs/python.md.
//
// Conventions: SI units as in the library; results are plain Python objects (dicts, lists,
// floats) with the same fields as the result files; time histories are numpy arrays keyed by
// the trajectory.csv column names. io::InputError becomes liftoff.InputError (a ValueError)
// with the same message as the command line; std::invalid_argument becomes ValueError; any
// other std::exception becomes RuntimeError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/io/warm_start.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/flight_report.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/outcome_json.hpp"
#include "liftoff/io/provenance.hpp"
#include "liftoff/io/version.hpp"
#include "liftoff/io/yaml_json.hpp"
#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/io/zones_file.hpp"
#include "liftoff/outputs/impact_point.hpp"
#include "liftoff/outputs/orbital_elements.hpp"
#include "liftoff/staging/optimal_staging.hpp"

namespace py = pybind11;
using namespace liftoff;

namespace {

constexpr double kRadToDeg = 180.0 / constants::pi;

// nlohmann::json -> Python object through the json module (exact for every JSON value).
py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// trajectory.csv text -> {column: numpy array}; empty cells (e.g. the IIP while orbital) are NaN.
py::dict columns_of_csv(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  if (std::getline(in, line)) {
    std::istringstream hs(line);
    std::string name;
    while (std::getline(hs, name, ',')) names.push_back(name);
    cols.resize(names.size());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::size_t start = 0;
    for (std::size_t c = 0; c < names.size(); ++c) {
      std::size_t end = line.find(',', start);
      if (end == std::string::npos) end = line.size();
      const std::string cell = line.substr(start, end - start);
      double v = nan;
      if (!cell.empty()) {
        char* stop = nullptr;
        v = std::strtod(cell.c_str(), &stop);
        if (stop == cell.c_str()) v = nan;
      }
      cols[c].push_back(v);
      start = end < line.size() ? end + 1 : line.size();
    }
  }
  py::dict out;
  for (std::size_t c = 0; c < names.size(); ++c) {
    py::array_t<double> a(static_cast<py::ssize_t>(cols[c].size()));
    auto m = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < cols[c].size(); ++i) m(static_cast<py::ssize_t>(i)) = cols[c][i];
    out[py::str(names[c])] = a;
  }
  return out;
}

Vec3<double> vec3(const std::vector<double>& v, const char* what) {
  if (v.size() != 3) throw std::invalid_argument(std::string(what) + " must have 3 components");
  return {v[0], v[1], v[2]};
}

earth::EarthModel earth_model(const std::string& name) {
  if (name == "wgs84") return earth::EarthModel::wgs84();
  if (name == "sphere") return earth::EarthModel::sphere();
  throw std::invalid_argument("earth model must be 'wgs84' or 'sphere', not '" + name + "'");
}

py::dict flight_dict(const flight::FlightResult<double>& fr, const Mission& m,
                     const flight::FlightInputs<double>& inputs, const std::string& out_dir) {
  nlohmann::json summary = io::flight_json(fr, m, inputs);
  io::ensure_finite(summary);
  const std::string csv = io::trajectory_csv(fr, m);
  if (!out_dir.empty())
    io::write_outputs(out_dir, {{"trajectory.csv", csv}, {"summary.json", summary.dump(2) + "\n"}});
  py::dict d;
  d["trajectory"] = columns_of_csv(csv);
  d["summary"] = to_python(summary);
  d["ok"] = fr.ok();
  d["message"] = fr.message;
  return d;
}

py::dict sizing_dict(const staging::StagingResult& r) {
  py::dict d;
  d["lagrange_multiplier_m_s"] = r.lagrange_multiplier_m_s;
  d["liftoff_mass_kg"] = r.liftoff_mass_kg;
  d["payload_mass_kg"] = r.payload_mass_kg;
  d["total_delta_v_m_s"] = r.total_delta_v_m_s;
  py::list stages;
  for (const auto& s : r.stages) {
    py::dict sd;
    sd["name"] = s.name;
    sd["delta_v_m_s"] = s.delta_v_m_s;
    sd["mass_ratio"] = s.mass_ratio;
    sd["initial_mass_kg"] = s.initial_mass_kg;
    sd["structural_mass_kg"] = s.structural_mass_kg;
    sd["propellant_mass_kg"] = s.propellant_mass_kg;
    sd["payload_ratio"] = s.payload_ratio;
    stages.append(sd);
  }
  d["stages"] = stages;
  return d;
}

}  // namespace

PYBIND11_MODULE(_liftoff, mod) {
  mod.doc() = "liftoff: simultaneous stage and trajectory design of launch vehicles (C++ core).";
  mod.attr("__version__") = io::kProgramVersion;
  mod.attr("RESULT_SCHEMA_VERSION") = io::kResultSchemaVersion;
  mod.def("version_text", &io::version_text, "version_text() -> str: what `liftoff --version` prints.");
  mod.def("_set_default_land_data", [](const std::string& f) { liftoff::io::set_default_land_data(f); }, py::arg("file"),
          "The land polygons (GeoJSON) that keep_out: {land: true} uses when neither land_file nor $LIFTOFF_LAND_DATA names one.");

  // Never destroyed: a Python object must not be released after the interpreter is finalised.
  static auto* input_error = new py::exception<io::InputError>(mod, "InputError", PyExc_ValueError);
  input_error->doc() = "Bad input (mission file, option): the same message as the command line.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      (*input_error)(e.what());
    }
  });
  // What the command line reports with exit 2 (std::invalid_argument of a mission, e.g. "the
  // initial guess does not fly") is an InputError here too.
  auto as_input_error = [](auto&& run) {
    try {
      return run();
    } catch (const std::invalid_argument& e) {
      throw io::InputError(e.what());
    }
  };

  py::class_<io::MissionFile>(mod, "Mission",
                      "A validated mission (vehicle, launch site, phases, optional optimize section). "
                      "Create it with load_mission() or parse_mission().")
      .def(py::init<const io::MissionFile&>(), py::arg("other"),
           "Mission(other): a copy (the Python class liftoff.Mission derives from this one)")
      .def_readonly("name", &Mission::name, "the mission's name")
      .def_readonly("source_file", &Mission::source_file, "the file it was read from")
      .def_readonly("source_sha256", &Mission::source_sha256, "SHA-256 of the text as read (result.json mission_file.sha256)")
      .def_property_readonly(
          "phase_names",
          [](const io::MissionFile& m) {
            std::vector<std::string> n;
            for (const auto& p : m.phases) n.push_back(p.name);
            return n;
          },
          "names of the flight phases, in order")
      .def_property_readonly("has_optimize", [](const io::MissionFile& m) { return m.problem.present; },
                             "True if the mission has an optimize section")
      .def("__repr__", [](const io::MissionFile& m) { return "<liftoff.Mission '" + m.name + "'>"; });

  mod.def(
      "yaml_to_json",
      [](const std::string& text, const std::string& file) { return to_python(io::yaml_to_json(text, file)); },
      py::arg("text"), py::arg("file_name") = "<string>",
      "yaml_to_json(text, file_name='<string>') -> dict\n\n"
      "The YAML document as Python objects, typed as the mission loader reads it (plain scalars that "
      "parse as numbers are numbers; quoted ones stay strings). Raises InputError on a syntax error.");
  mod.def("sha256_hex", [](const py::bytes& b) { return io::sha256_hex(std::string(b)); }, py::arg("data"),
          "sha256_hex(data: bytes) -> str: the SHA-256 (hex) liftoff records for a mission file.");
  mod.def("load_mission", &io::load_mission, py::arg("path"),
          "load_mission(path) -> Mission\n\n"
          "Read and validate a mission file (YAML, docs/mission-file.md). Raises InputError naming "
          "the file, key, line and reason.");
  mod.def("parse_mission", &io::parse_mission, py::arg("text"), py::arg("file_name") = "<string>",
          "parse_mission(text, file_name='<string>') -> Mission\n\n"
          "Validate a mission given as YAML (or JSON, which is YAML) text; file_name is used in "
          "error messages. Raises InputError.");

  mod.def(
      "simulate",
      [as_input_error](const io::MissionFile& m, bool adaptive, const std::string& out) {
        const auto inputs = as_input_error([&] { return flight::nominal_inputs(m); });
        flight::SimulationOptions so;
        so.adaptive = adaptive;
        so.output_step_s = m.integration.output_step_s;
        flight::FlightResult<double> fr;
        {
          py::gil_scoped_release release;
          fr = as_input_error([&] { return flight::simulate(m, inputs, so); });
        }
        return flight_dict(fr, m, inputs, out);
      },
      py::arg("mission"), py::arg("adaptive") = false, py::arg("out") = "",
      "simulate(mission, adaptive=False, out='') -> dict\n\n"
      "Fly the mission with the steering given in the file (liftoff simulate). Returns\n"
      "{'trajectory': {column: numpy array} (the trajectory.csv columns, NaN where blank),\n"
      " 'summary': dict (summary.json), 'ok': bool, 'message': str}.\n"
      "adaptive: use the adaptive reference integrator instead of fixed RK4.\n"
      "out: if given, also write trajectory.csv and summary.json into that directory.");

  mod.def(
      "optimize",
      [as_input_error](const io::MissionFile& written, const std::string& solver_in, int max_iterations, bool verbose,
                       const std::string& out, const std::string& warm_start) {
        if (!written.problem.present)
          throw io::InputError(written.source_file + ": optimize: missing (required for liftoff optimize)");
        // warm_start: an earlier result.json's text (io/warm_start.hpp), empty for the program's guess.
        const io::MissionFile m = warm_start.empty() ? written : as_input_error([&] {
          nlohmann::json j;
          try {
            j = nlohmann::json::parse(warm_start);
          } catch (const std::exception& e) {
            throw io::InputError(std::string("warm_start: not a result.json: ") + e.what());
          }
          return io::warm_started(written, j, "warm_start").mission;
        });
        auto problem_ptr = as_input_error([&] { return std::make_unique<design::LaunchProblem>(m); });
        design::LaunchProblem& problem = *problem_ptr;
        design::SolverOptions so;
        so.max_iterations = max_iterations > 0 ? max_iterations : m.problem.max_iterations;
        so.tolerance = m.problem.tolerance;
        so.verbose = verbose;
        const auto parsed = design::parse_name<design::Solver>(solver_in);
        if (!solver_in.empty() && !parsed)
          throw io::InputError("solver must be " + design::name_list<design::Solver>() + ", not '" + solver_in + "'");
        const design::Solver solver = parsed.value_or(m.problem.solver);
        design::OptimizationOutcome outcome;
        {
          py::gil_scoped_release release;
          outcome = as_input_error([&] { return design::optimize(problem, solver, so); });
        }
        nlohmann::json result = io::outcome_json(problem, outcome);
        io::ensure_finite(result);
        const std::string csv = io::trajectory_csv(outcome.flight, m);
        if (!out.empty())
          io::write_outputs(out, {{"trajectory.csv", csv}, {"result.json", result.dump(2) + "\n"}});
        py::dict d;
        d["result"] = to_python(result);
        d["trajectory"] = columns_of_csv(csv);
        d["status"] = outcome.status;
        return d;
      },
      py::arg("mission"), py::arg("solver") = "", py::arg("max_iterations") = 0,
      py::arg("verbose") = false, py::arg("out") = "", py::arg("warm_start") = "",
      "optimize(mission, solver='', max_iterations=0, verbose=False, out='', warm_start='') -> dict\n\n"
      "Solve problem P_I of the mission's optimize section and verify it by an adaptive re-flight\n"
      "(liftoff optimize). Returns {'result': dict (result.json), 'trajectory': {column: numpy\n"
      "array}, 'status': 'optimal' | 'acceptable' | 'reflight_failed' | 'infeasible' | 'stagnated' |\n"
      "'iteration_limit' | 'failed'}.\n"
      "solver: 'ipopt' or 'slsqp' (default: the mission's). max_iterations: override (0 = the\n"
      "mission's). verbose: iteration log on stderr. out: also write result.json and\n"
      "trajectory.csv into that directory. warm_start: an earlier result.json (its text) to start from.");

  mod.def(
      "optimal_staging",
      [](const std::vector<py::dict>& stages, double total_dv, double payload, py::object fairing) {
        std::vector<staging::StageSpec> specs;
        for (const auto& s : stages) {
          specs.push_back({s.contains("name") ? s["name"].cast<std::string>() : std::string("stage") +
                                                                                    std::to_string(specs.size() + 1),
                           s["exhaust_velocity_m_s"].cast<double>(), s["structural_fraction"].cast<double>()});
        }
        staging::FairingSpec f{};
        const staging::FairingSpec* fp = nullptr;
        if (!fairing.is_none()) {
          py::dict fd = fairing.cast<py::dict>();
          f.mass_kg = fd["mass_kg"].cast<double>();
          f.stage_index = fd["stage_index"].cast<int>();
          f.jettison_fraction_of_stage_propellant =
              fd.contains("jettison_fraction_of_stage_propellant")
                  ? fd["jettison_fraction_of_stage_propellant"].cast<double>()
                  : 0.0;
          fp = &f;
        }
        return sizing_dict(staging::optimal_staging(specs, total_dv, payload, fp));
      },
      py::arg("stages"), py::arg("total_delta_v_m_s"), py::arg("payload_mass_kg"), py::arg("fairing") = py::none(),
      "optimal_staging(stages, total_delta_v_m_s, payload_mass_kg, fairing=None) -> dict\n\n"
      "Loss-free optimal staging (problem P_S, liftoff stage). stages: list of dicts, bottom first,\n"
      "with 'exhaust_velocity_m_s', 'structural_fraction' (m_s/(m_s+m_p)) and optionally 'name'.\n"
      "fairing: None or {'mass_kg', 'stage_index' (0-based), 'jettison_fraction_of_stage_propellant'}.\n"
      "Returns {'lagrange_multiplier_m_s', 'liftoff_mass_kg', 'payload_mass_kg', 'total_delta_v_m_s',\n"
      "'stages': [{'name', 'delta_v_m_s', 'mass_ratio', 'initial_mass_kg', 'structural_mass_kg',\n"
      "'propellant_mass_kg', 'payload_ratio'}]}. Raises ValueError for invalid or infeasible inputs.");

  mod.def(
      "atmosphere",
      [](double altitude_m) {
        const auto s = atmosphere::Us1976{}.at(altitude_m);
        py::dict d;
        d["altitude_m"] = altitude_m;
        d["temperature_K"] = s.temperature_K;
        d["pressure_Pa"] = s.pressure_Pa;
        d["density_kg_m3"] = s.density_kg_m3;
        d["speed_of_sound_m_s"] = s.speed_of_sound_m_s;
        return d;
      },
      py::arg("altitude_m"),
      "atmosphere(altitude_m) -> dict\n\n"
      "U.S. Standard Atmosphere 1976 at a geometric altitude [m]: {'altitude_m', 'temperature_K',\n"
      "'pressure_Pa', 'density_kg_m3', 'speed_of_sound_m_s'}.");

  mod.def(
      "iip",
      [](const std::vector<double>& r, const std::vector<double>& v, double t,
         const std::string& earth) -> py::object {
        const auto p = outputs::analytic_iip_ellipsoid(vec3(r, "r"), vec3(v, "v"), t, earth_model(earth));
        if (!p) return py::none();
        py::dict d;
        d["latitude_deg"] = p->latitude_rad * kRadToDeg;
        d["longitude_deg"] = p->longitude_rad * kRadToDeg;
        d["time_to_impact_s"] = p->time_to_impact_s;
        d["central_angle_deg"] = p->central_angle_rad * kRadToDeg;
        return d;
      },
      py::arg("r_eci_m"), py::arg("v_eci_m_s"), py::arg("time_s") = 0.0, py::arg("earth") = "wgs84",
      "iip(r_eci_m, v_eci_m_s, time_s=0.0, earth='wgs84') -> dict or None\n\n"
      "Analytic instantaneous impact point on the ellipsoid of an inertial state (ECI position [m],\n"
      "velocity [m/s]) at time_s after lift-off (the Earth has turned by omega*t). Returns\n"
      "{'latitude_deg' (geodetic), 'longitude_deg', 'time_to_impact_s', 'central_angle_deg'}, or\n"
      "None if the trajectory does not reach the surface (orbital). earth: 'wgs84' or 'sphere'.");

  mod.def(
      "elements",
      [](const std::vector<double>& r, const std::vector<double>& v, const std::string& earth) {
        const auto e = outputs::orbital_elements(vec3(r, "r"), vec3(v, "v"), earth_model(earth).gm_m3_s2);
        py::dict d;
        d["semi_major_axis_m"] = e.semi_major_axis_m;
        d["eccentricity"] = e.eccentricity;
        d["inclination_deg"] = e.inclination_rad * kRadToDeg;
        d["raan_deg"] = e.raan_rad * kRadToDeg;
        d["argument_of_perigee_deg"] = e.argument_of_perigee_rad * kRadToDeg;
        d["true_anomaly_deg"] = e.true_anomaly_rad * kRadToDeg;
        d["perigee_radius_m"] = e.perigee_radius_m;
        d["apogee_radius_m"] = e.apogee_radius_m;
        d["semilatus_rectum_m"] = e.semilatus_rectum_m;
        d["specific_energy_J_kg"] = e.specific_energy_J_kg;
        d["raan_defined"] = e.raan_defined;
        d["argument_of_perigee_defined"] = e.argument_of_perigee_defined;
        return d;
      },
      py::arg("r_eci_m"), py::arg("v_eci_m_s"), py::arg("earth") = "wgs84",
      "elements(r_eci_m, v_eci_m_s, earth='wgs84') -> dict\n\n"
      "Classical orbital elements of an inertial state (Vallado rv2coe; conventions in\n"
      "docs/models/outputs.md): semi_major_axis_m, eccentricity, inclination_deg, raan_deg,\n"
      "argument_of_perigee_deg, true_anomaly_deg, perigee_radius_m, apogee_radius_m (inf if not\n"
      "elliptic), semilatus_rectum_m, specific_energy_J_kg, raan_defined, argument_of_perigee_defined.");

  mod.def(
      "geodetic",
      [](const std::vector<double>& r, const std::string& earth) {
        const auto g = earth::geodetic_from_ecef(vec3(r, "r"), earth_model(earth));
        py::dict d;
        d["latitude_deg"] = g.latitude_rad * kRadToDeg;
        d["longitude_deg"] = g.longitude_rad * kRadToDeg;
        d["altitude_m"] = g.altitude_m;
        return d;
      },
      py::arg("r_ecef_m"), py::arg("earth") = "wgs84",
      "geodetic(r_ecef_m, earth='wgs84') -> dict\n\n"
      "Geodetic latitude, longitude [deg] and altitude [m] of an Earth-fixed (ECEF) position [m].");
}

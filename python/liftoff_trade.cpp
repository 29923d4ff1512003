// liftoff._trade: the trade-study core (src/liftoff/trade) for python/liftoff/sweep.py.
// Everything crosses as plain Python objects (str, float, list, dict) so that the tasks
// and their results pickle for any concurrent.futures executor (Dask included).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/io/zones_file.hpp"
#include "liftoff/trade/sweep.hpp"

namespace py = pybind11;
using namespace liftoff;

namespace {

std::vector<trade::SweepAxis> axes_of(const std::vector<std::string>& keys, const std::vector<std::vector<double>>& values) {
  if (keys.size() != values.size()) throw io::InputError("sweep: one list of values per key");
  std::vector<trade::SweepAxis> axes;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (values[k].empty()) throw io::InputError("sweep: no values for " + keys[k]);
    axes.push_back({trade::parse_key_path(keys[k]), values[k]});
  }
  return axes;
}

}  // namespace

PYBIND11_MODULE(_trade, mod) {
  mod.doc() = "liftoff trade-study core (continuation plan and one point's solve).";
  mod.def("_set_default_land_data", [](const std::string& f) { liftoff::io::set_default_land_data(f); }, py::arg("file"),
          "The land polygons (GeoJSON) that keep_out: {land: true} uses when neither land_file nor $LIFTOFF_LAND_DATA names one.");
  // InputError is liftoff._liftoff.InputError (a ValueError), as for every other call.
  static py::object input_error = py::module_::import("liftoff._liftoff").attr("InputError");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  mod.def(
      "plan",
      [](const std::string& text, const std::string& file, const std::vector<std::string>& keys,
         const std::vector<std::vector<double>>& values) {
        const trade::SweepPlan plan = trade::plan_sweep(text, file, axes_of(keys, values));
        py::dict d;
        d["anchor"] = plan.anchor;
        d["parent"] = plan.parent;
        d["size"] = plan.grid.size();
        return d;
      },
      py::arg("text"), py::arg("file_name"), py::arg("keys"), py::arg("values"),
      "plan(text, file_name, keys, values) -> {'anchor', 'parent', 'size'}: checks every point's mission\n"
      "and returns the continuation tree (grid order: first key outermost). Raises InputError.");

  mod.def(
      "solve_point",
      [](const std::string& text, const std::string& file, const std::vector<std::string>& keys,
         const std::vector<double>& point_values, const std::optional<std::vector<double>>& warm,
         const std::string& solver, int max_iterations) {
        std::vector<std::vector<double>> single;
        for (double v : point_values) single.push_back({v});
        trade::PointResult r;
        {
          py::gil_scoped_release release;
          const auto axes = axes_of(keys, single);
          const io::MissionFile m = trade::mission_with(YAML::Load(text), file, axes, point_values);
          Eigen::VectorXd x0;
          if (warm) x0 = Eigen::Map<const Eigen::VectorXd>(warm->data(), long(warm->size()));
          r = trade::solve_point(m, warm ? &x0 : nullptr, {design::parse_name<design::Solver>(solver), max_iterations});
        }
        py::dict d;
        d["status"] = r.status;
        d["start"] = r.start;
        d["result_json"] = r.result.is_null() ? std::string() : r.result.dump();
        d["trajectory_csv"] = r.trajectory_csv;
        d["x"] = std::vector<double>(r.x.data(), r.x.data() + r.x.size());
        d["iterations"] = r.iterations;
        d["total_iterations"] = r.total_iterations;
        d["wall_time_s"] = r.wall_time_s;
        d["diagnosis"] = r.diagnosis;
        return d;
      },
      py::arg("text"), py::arg("file_name"), py::arg("keys"), py::arg("values"), py::arg("warm") = py::none(),
      py::arg("solver") = "", py::arg("max_iterations") = 0,
      "solve_point(text, file_name, keys, values, warm=None, solver='', max_iterations=0) -> dict\n"
      "Solves the mission with each key set to its value, from `warm` (a neighbour's x) if given,\n"
      "retried from the default guess if that fails (the GIL is released meanwhile).");
}

#include "liftoff/trade/sweep.hpp"

#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

#include "liftoff/design/status.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/yaml_reader.hpp"

namespace liftoff::trade {

SweepPlan plan_sweep(const std::string& yaml_text, const std::string& file, std::vector<SweepAxis> axes) {
  if (axes.empty()) throw io::InputError("liftoff sweep: give at least one --set KEY=SPEC");
  for (std::size_t i = 0; i < axes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (axes[i].key.text == axes[j].key.text) throw io::InputError(fmt::format("--set {}: given twice", axes[i].key.text));
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw io::InputError(fmt::format("{}:{}: {}", file, e.mark.line + 1, e.msg));
  }
  (void)io::parse_mission(yaml_text, file);  // the file itself must be valid
  SweepPlan plan;
  plan.file = file;
  std::vector<std::optional<double>> file_values;
  for (const auto& a : axes) file_values.push_back(number_at(root, a.key, file));
  plan.grid.axes = std::move(axes);
  for (std::size_t p = 0; p < plan.grid.size(); ++p)
    plan.missions.push_back(mission_with(root, file, plan.grid.axes, plan.grid.values(p)));
  plan.anchor = anchor_indices(plan.grid, file_values);
  plan.parent = continuation_parents(plan.grid, plan.anchor);
  return plan;
}

const Eigen::VectorXd* warm_start_of(const SweepPlan& plan, const std::vector<PointResult>& done, std::size_t point,
                                     long* from) {
  for (long a = plan.parent[point]; a >= 0; a = plan.parent[std::size_t(a)]) {
    if (design::accepted(done[std::size_t(a)].status)) {
      if (from) *from = a;
      return &done[std::size_t(a)].x;
    }
  }
  if (from) *from = -1;
  return nullptr;
}

namespace {

nlohmann::json to_json(const PointResult& r) {
  return {{"status", r.status}, {"start", r.start}, {"warm_from", r.warm_from}, {"result", r.result},
          {"trajectory_csv", r.trajectory_csv}, {"x", std::vector<double>(r.x.data(), r.x.data() + r.x.size())},
          {"iterations", r.iterations}, {"total_iterations", r.total_iterations}, {"wall_time_s", r.wall_time_s},
          {"diagnosis", r.diagnosis}};
}

PointResult from_json(const nlohmann::json& j) {
  PointResult r;
  r.status = j["status"];
  r.start = j["start"];
  r.warm_from = j["warm_from"];
  r.result = j["result"];
  r.trajectory_csv = j["trajectory_csv"];
  const auto x = j["x"].get<std::vector<double>>();
  r.x = Eigen::Map<const Eigen::VectorXd>(x.data(), long(x.size()));
  r.iterations = j["iterations"];
  r.total_iterations = j["total_iterations"];
  r.wall_time_s = j["wall_time_s"];
  r.diagnosis = j["diagnosis"];
  return r;
}

PointResult solve_in_tree(const SweepPlan& plan, const std::vector<PointResult>& done, std::size_t p,
                          const PointOptions& options) {
  long from = -1;
  const Eigen::VectorXd* warm = warm_start_of(plan, done, p, &from);
  PointResult r = solve_point(plan.missions[p], warm, options);
  if (warm) r.warm_from = from;
  return r;
}

// One child process per point (at most `jobs` at a time): IPOPT 3.11's linear solver MUMPS
// 5.5 keeps module-level state and crashes when two solves run in threads of one process
// (measured; docs/trade-studies.md). The parent is single-threaded when it forks.
struct Child {
  pid_t pid;
  std::size_t point;
  std::string file;
};

Child launch(const SweepPlan& plan, const std::vector<PointResult>& done, std::size_t p, const PointOptions& o) {
  char name[] = "/tmp/liftoff-sweep-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot create a temporary file: {}", std::strerror(errno)));
  ::close(fd);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    int rc = 0;
    try {
      const std::string text = to_json(solve_in_tree(plan, done, p, o)).dump();
      std::ofstream f(name, std::ios::binary);
      f << text;
      rc = f ? 0 : 3;
    } catch (...) {
      rc = 4;
    }
    std::fflush(nullptr);
    ::_exit(rc);
  }
  return {pid, p, name};
}

PointResult collect(const Child& c, int status) {
  std::ifstream f(c.file, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  std::remove(c.file.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    PointResult r;
    r.start = "default guess";
    r.diagnosis = WIFSIGNALED(status) ? fmt::format("the solving process died (signal {})", WTERMSIG(status))
                                      : fmt::format("the solving process failed (exit {})", WEXITSTATUS(status));
    return r;
  }
  return from_json(nlohmann::json::parse(s.str()));
}

}  // namespace

std::vector<PointResult> run_sweep(const SweepPlan& plan, const SweepOptions& options) {
  const std::size_t n = plan.grid.size();
  std::vector<PointResult> results(n);
  std::vector<std::vector<std::size_t>> children(n);
  std::deque<std::size_t> ready;
  for (std::size_t p = 0; p < n; ++p) {
    if (plan.parent[p] < 0) ready.push_back(p);
    else children[std::size_t(plan.parent[p])].push_back(p);
  }
  auto finish = [&](std::size_t p, PointResult r) {
    results[p] = std::move(r);
    for (std::size_t c : children[p]) ready.push_back(c);
    if (options.on_done) options.on_done(p, results[p]);
  };
  if (options.jobs <= 1) {  // in this process, in the same order a pool would follow
    while (!ready.empty()) {
      const std::size_t p = ready.front();
      ready.pop_front();
      finish(p, solve_in_tree(plan, results, p, options.point));
    }
    return results;
  }
  std::vector<Child> running;
  while (!ready.empty() || !running.empty()) {
    while (!ready.empty() && int(running.size()) < options.jobs) {
      running.push_back(launch(plan, results, ready.front(), options.point));
      ready.pop_front();
    }
    int status = 0;
    pid_t pid;
    while ((pid = ::waitpid(-1, &status, 0)) < 0 && errno == EINTR) {
    }
    if (pid < 0) throw std::runtime_error(fmt::format("waitpid failed: {}", std::strerror(errno)));
    for (std::size_t k = 0; k < running.size(); ++k) {
      if (running[k].pid != pid) continue;
      const Child c = running[k];
      running.erase(running.begin() + long(k));
      finish(c.point, collect(c, status));
      break;
    }
  }
  return results;
}

std::string point_folder(std::size_t i) { return fmt::format("points/{:04d}", i); }

namespace {

std::string csv_field(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string number_field(const nlohmann::json& j, double factor = 1.0) {
  if (!j.is_number()) return "";
  return fmt::format("{:.10g}", j.get<double>() * factor);
}

}  // namespace

std::string sweep_csv(const SweepPlan& plan, const std::vector<PointResult>& results) {
  std::string out = "point";
  for (const auto& a : plan.grid.axes) out += "," + csv_field(a.key.text);
  out += ",status,objective,objective_kg,liftoff_mass_kg,payload_mass_kg,final_altitude_km,final_perigee_km,"
         "final_apogee_km,final_inclination_deg,binding_constraints,iterations,total_iterations,start,warm_from,"
         "wall_time_s,folder,diagnosis\n";
  for (std::size_t p = 0; p < results.size(); ++p) {
    const PointResult& r = results[p];
    const nlohmann::json& j = r.result;
    out += std::to_string(p);
    for (double v : plan.grid.values(p)) {
      out += ',';  // (not "," + text: GCC 12 warns falsely, -Wrestrict)
      out += number_text(v);
    }
    const nlohmann::json none;
    const auto& orbit = j.is_object() && j.contains("final_orbit") ? j["final_orbit"] : none;
    auto at = [&](const nlohmann::json& o, const char* k) -> const nlohmann::json& {
      return o.is_object() && o.contains(k) ? o[k] : none;
    };
    std::string objective_kg;
    const std::string objective = at(j, "objective").is_string() ? at(j, "objective").get<std::string>() : "";
    if (const auto e = design::parse_name<design::Objective>(objective)) {
      switch (*e) {
        case design::Objective::min_liftoff_mass: objective_kg = number_field(at(j, "liftoff_mass_kg")); break;
        case design::Objective::max_payload: objective_kg = number_field(at(j, "payload_mass_kg")); break;
        case design::Objective::max_final_mass: objective_kg = number_field(at(orbit, "mass_kg")); break;
      }
    }
    std::string binding;
    for (const auto& s : at(j, "sensitivities").is_array() ? j["sensitivities"] : nlohmann::json::array())
      if (s["kind"] == "limit") binding += (binding.empty() ? "" : "; ") + s["constraint"].get<std::string>();
    out += fmt::format(",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3f},{},{}\n", r.status, objective, objective_kg,
                       number_field(at(j, "liftoff_mass_kg")), number_field(at(j, "payload_mass_kg")),
                       number_field(at(orbit, "altitude_m"), 1e-3), number_field(at(orbit, "perigee_altitude_m"), 1e-3),
                       number_field(at(orbit, "apogee_altitude_m"), 1e-3), number_field(at(orbit, "inclination_deg")),
                       csv_field(binding), r.iterations, r.total_iterations, csv_field(r.start),
                       r.warm_from >= 0 ? std::to_string(r.warm_from) : std::string(), r.wall_time_s,
                       r.result.is_null() ? std::string() : point_folder(p), csv_field(r.diagnosis));
  }
  return out;
}

}  // namespace liftoff::trade

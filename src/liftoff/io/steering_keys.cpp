#include "liftoff/io/steering_keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "liftoff/earth/constants.hpp"
#include "liftoff/flight/steering/registry.hpp"
#include "liftoff/io/input_limits.hpp"

namespace liftoff::io {
namespace {

constexpr double kDeg = constants::deg;

bool scalar_form(const flight::AnyLaw& law) {
  return std::visit([](const auto& l) { return l.scalar_form; }, law);
}

// The laws written as `{law: name, ...}` with their own keys.
std::string keyed_laws() {
  std::string out;
  for (const auto& law : flight::all_laws())
    if (!scalar_form(law) && flight::law_name(law) != flight::PitchYawLaw::name)
      out += (out.empty() ? "" : ", ") + std::string(flight::law_name(law));
  return out;
}

std::string scalar_laws() {
  std::string out;
  for (const auto& law : flight::all_laws())
    if (scalar_form(law)) out += (out.empty() ? "" : ", ") + std::string(flight::law_name(law));
  return out;
}

// pitch_yaw: `{pitch_deg: [...], yaw_deg: [...]}` or `{nodes: n}`, optionally `start: free`.
mission::Steering parse_pitch_yaw(const YamlReader& rd, const YAML::Node& s, const std::string& path) {
  mission::Steering st;
  st.law = flight::PitchYawLaw::name;
  rd.check_keys(s, path, {"law", "pitch_deg", "yaw_deg", "nodes", "start"});
  if (rd.has(s, "start")) {  // issue 9: the attitude may jump at the phase start
    const std::string start = rd.string(s, path, "start");
    if (start != "free" && start != "continuous")
      rd.fail(s["start"], path + ".start", fmt::format("unknown start '{}' (continuous, free)", start));
    st.start_free = start == "free";
  }
  // A free start is a node of its own, first in the list: its guess is left to the optimizer's
  // rule (nodes: n) or copied from the first given node.
  auto add_start_node = [&] {
    if (!st.start_free) return;
    st.values.insert(st.values.begin(), {st.values[0], st.values[1]});
  };
  if (rd.has(s, "nodes")) {
    if (rd.has(s, "pitch_deg") || rd.has(s, "yaw_deg"))
      rd.fail(s, path, "give either nodes (an initial guess is built) or pitch_deg and yaw_deg");
    const int n = rd.integer(s, path, "nodes");
    if (n < 1 || n > limits::max_nodes_per_phase)
      rd.fail(s["nodes"], path + ".nodes", fmt::format("must lie in 1..{}", limits::max_nodes_per_phase));
    st.values.assign(2 * std::size_t(n), std::nan(""));  // filled by design::fill_initial_steering
    add_start_node();
    return st;
  }
  const auto pitch = rd.numbers(s, path, "pitch_deg");
  const auto yaw = rd.numbers(s, path, "yaw_deg");
  if (pitch.empty()) rd.fail(s["pitch_deg"], path + ".pitch_deg", "must list at least one node");
  if (pitch.size() != yaw.size())
    rd.fail(s["yaw_deg"], path + ".yaw_deg", fmt::format("has {} nodes but pitch_deg has {}", yaw.size(), pitch.size()));
  if (pitch.size() > static_cast<std::size_t>(limits::max_nodes_per_phase))
    rd.fail(s["pitch_deg"], path + ".pitch_deg", fmt::format("at most {} nodes", limits::max_nodes_per_phase));
  for (std::size_t i = 0; i < pitch.size(); ++i) {
    if (std::abs(pitch[i]) > 90.0) rd.fail(s["pitch_deg"][i], fmt::format("{}.pitch_deg[{}]", path, i), "must lie in [-90, 90]");
    if (std::abs(yaw[i]) > 720.0) rd.fail(s["yaw_deg"][i], fmt::format("{}.yaw_deg[{}]", path, i), "must lie in [-720, 720]");
    st.values.push_back(pitch[i] * kDeg);
    st.values.push_back(yaw[i] * kDeg);
  }
  add_start_node();
  return st;
}

// `{law: name, key: value, ...}`: the keys the law declares, in the order of its values.
mission::Steering parse_keyed(const YamlReader& rd, const YAML::Node& s, const std::string& path, const flight::AnyLaw& law) {
  mission::Steering st;
  st.law = std::string(flight::law_name(law));
  const auto keys = std::visit([](const auto& l) { return l.keys(); }, law);
  std::string allowed = "law";
  for (const auto& k : keys) allowed += std::string(", ") + k.key;
  for (auto it = s.begin(); it != s.end(); ++it) {
    const std::string key = it->first.Scalar();
    const bool known = key == "law" || std::any_of(keys.begin(), keys.end(), [&](const flight::LawKey& k) { return key == k.key; });
    if (!known) rd.fail(it->first, path + "." + key, fmt::format("unknown key for law {} (allowed: {})", st.law, allowed));
  }
  for (const auto& k : keys) {
    if (!rd.has(s, k.key)) {
      st.values.push_back(k.default_value);
      continue;
    }
    const double v = rd.number(s, path, k.key);
    if (v < k.min || v > k.max) rd.fail(s[k.key], path + "." + k.key, fmt::format("must lie in [{}, {}]", k.min, k.max));
    st.values.push_back(v * k.to_si);
  }
  return st;
}

}  // namespace

std::string steering_forms() {
  return fmt::format("{}, {{pitch_deg, yaw_deg}} / {{nodes}}, or {{law: {}, ...}}", scalar_laws(), keyed_laws());
}

mission::Steering parse_steering(const YamlReader& rd, const YAML::Node& s, const std::string& path) {
  if (!s) rd.fail(s, path, "missing (required): " + steering_forms());
  if (s.IsScalar()) {
    const std::string k = s.Scalar();
    const flight::AnyLaw* law = flight::find_law(k);
    if (!law || !scalar_form(*law))
      rd.fail(s, path, fmt::format("unknown steering '{}' ({}, or a map with pitch_deg/yaw_deg, nodes or law)", k, scalar_laws()));
    mission::Steering st;
    st.law = k;
    return st;
  }
  rd.require_map(s, path);
  if (rd.has(s, "law")) {
    const std::string name = rd.string(s, path, "law");
    const flight::AnyLaw* law = flight::find_law(name);
    if (!law)
      rd.fail(s["law"], path + ".law", fmt::format("unknown law '{}' (pitch_yaw, {}; or write {} as a bare name)", name,
                                                    keyed_laws(), scalar_laws()));
    if (scalar_form(*law))
      rd.fail(s["law"], path + ".law", fmt::format("'{}' takes no settings: write `steering: {}`", name, name));
    if (name != flight::PitchYawLaw::name) return parse_keyed(rd, s, path, *law);
  }
  return parse_pitch_yaw(rd, s, path);
}

}  // namespace liftoff::io

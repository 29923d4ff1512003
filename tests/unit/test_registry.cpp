// The name registry (design/registry.hpp): the names the program reads and writes are exactly
// those the published schemas list (schema/mission.schema.json, schema/result.schema.json),
// every name parses back to its value, and unknown names are refused.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "liftoff/design/registry.hpp"
#include "liftoff/sequential/sequential.hpp"

using namespace liftoff::design;

namespace {

nlohmann::json schema(const char* file) {
  std::ifstream in(std::string(LIFTOFF_SOURCE_DIR) + "/schema/" + file);
  return nlohmann::json::parse(in);
}

std::set<std::string> as_set(const nlohmann::json& list) { return list.get<std::set<std::string>>(); }

template <class E>
std::set<std::string> registry_set() {
  const std::vector<std::string> all = names<E>();
  return {all.begin(), all.end()};
}

template <class E>
void expect_round_trip() {
  std::set<std::string> seen;
  for (const auto& n : EnumNames<E>::table) {
    EXPECT_TRUE(seen.insert(std::string(n.name)).second) << "name given twice: " << n.name;
    EXPECT_EQ(name_of(n.value), n.name);
    ASSERT_TRUE(parse_name<E>(n.name).has_value()) << n.name;
    EXPECT_EQ(*parse_name<E>(n.name), n.value) << n.name;
  }
  EXPECT_FALSE(parse_name<E>("").has_value());
  EXPECT_FALSE(parse_name<E>("IPOPT ").has_value());
}

}  // namespace

TEST(Registry, MissionFileNamesAreTheSchemas) {
  const auto props = schema("mission.schema.json")["$defs"]["optimize"]["properties"];
  EXPECT_EQ(registry_set<Objective>(), as_set(props["objective"]["enum"]));
  EXPECT_EQ(registry_set<Solver>(), as_set(props["solver"]["enum"]));
  EXPECT_EQ(registry_set<Transcription>(), as_set(props["transcription"]["enum"]));
}

TEST(Registry, ResultFileNamesAreTheSchemas) {
  const auto solver = schema("result.schema.json")["$defs"]["solver"]["properties"];
  EXPECT_EQ(registry_set<Transcription>(), as_set(solver["transcription"]["enum"]));
  // The solver's own ending is listed in its description ("...: a, b, c"; a free string in the schema).
  const std::string d = solver["status"]["description"].get<std::string>();
  std::set<std::string> listed;
  for (std::size_t at = d.find(": ") + 2, end = 0; end != std::string::npos; at = end + 2) {
    end = d.find(", ", at);
    listed.insert(d.substr(at, end == std::string::npos ? std::string::npos : end - at));
  }
  EXPECT_EQ(registry_set<SolveStatus>(), listed) << d;
}

TEST(Registry, EveryNameParsesBack) {
  expect_round_trip<Solver>();
  expect_round_trip<SolveStatus>();
  expect_round_trip<Objective>();
  expect_round_trip<Transcription>();
  expect_round_trip<liftoff::sequential::SequentialStatus>();
}

// The sequential loop's statuses and steps are the strings compare.json has always written (issue 25).
TEST(Registry, SequentialNamesAreThoseOfCompareJson) {
  using liftoff::sequential::SequentialStatus;
  using liftoff::sequential::SequentialStep;
  EXPECT_EQ(names<SequentialStatus>(), (std::vector<std::string>{"converged", "stalled", "diverged", "iteration_limit", "failed",
                                                                 "not_applicable", "unsupported"}));
  EXPECT_EQ(name_of(SequentialStep::convergence_check), "convergence check");
  EXPECT_EQ(name_of(SequentialStep::none), "");
}

TEST(Registry, ListsForMessages) {
  EXPECT_EQ(name_list<Solver>(), "ipopt or slsqp");
  EXPECT_EQ(name_list<Objective>(), "min_liftoff_mass, max_payload or max_final_mass");
  EXPECT_EQ(names<Solver>(), (std::vector<std::string>{"ipopt", "slsqp"}));
}

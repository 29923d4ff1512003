// Range-safety geometry: signed distance on the sphere against hand-computed values, its AD
// gradient against a finite difference, GeoJSON/TopoJSON decoding and the mission-file keys.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "liftoff/earth/constants.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/zones_file.hpp"
#include "liftoff/safety/range_constraints.hpp"
#include "liftoff/safety/zones.hpp"

namespace {

using namespace liftoff;
using safety::LatLonDeg;
constexpr double kDeg = constants::deg;

safety::Zone square(double lat0, double lon0, double half_deg) {
  safety::Zone z;
  z.name = "square";
  // Clockwise on purpose: make_polygon orients it.
  z.polygons.push_back(safety::make_polygon({{{lat0 - half_deg, lon0 - half_deg}, {lat0 + half_deg, lon0 - half_deg},
                                              {lat0 + half_deg, lon0 + half_deg}, {lat0 - half_deg, lon0 + half_deg}}},
                                            "test square"));
  return z;
}

double sd_deg(const safety::Zone& z, double lat_deg, double lon_deg) {
  return safety::signed_distance_rad(z, lat_deg * kDeg, lon_deg * kDeg) / kDeg;
}

// Hand computation: on the equator, a meridian edge (lon = const, from lat -1 to 1) is a great
// circle, and a point on the equator at a longitude offset d is exactly d from it.
TEST(SafetyZones, SignedDistanceOnTheEquatorAgainstHandValues) {
  const auto z = square(0.0, 10.0, 1.0);
  EXPECT_NEAR(sd_deg(z, 0.0, 10.0), 1.0, 1e-12);    // centre: 1 deg from the two meridian edges
  EXPECT_NEAR(sd_deg(z, 0.0, 10.5), 0.5, 1e-12);    // inside
  EXPECT_NEAR(sd_deg(z, 0.0, 12.0), -1.0, 1e-12);   // outside, foot inside the edge
  EXPECT_NEAR(sd_deg(z, 0.0, 11.0), 0.0, 1e-12);    // on an edge
  // Outside a corner: the nearest point is the vertex (1, 11); the great-circle distance to
  // (2, 12) by the haversine formula.
  const double d = 2 * std::asin(std::sqrt(std::pow(std::sin(0.5 * kDeg), 2) +
                                           std::cos(1 * kDeg) * std::cos(2 * kDeg) * std::pow(std::sin(0.5 * kDeg), 2)));
  EXPECT_NEAR(sd_deg(z, 2.0, 12.0), -d / kDeg, 1e-12);
  // Inside near the top edge: the edge is the great circle through (1, 9) and (1, 11), not the
  // parallel; by symmetry the meridian 10 E crosses it at right angles, at tan(lat) =
  // tan(1 deg) / cos(1 deg) (Napier's rule), so the distance from (0.9, 10) is that lat - 0.9.
  const double lat_mid = std::atan(std::tan(1 * kDeg) / std::cos(1 * kDeg)) / kDeg;
  EXPECT_NEAR(sd_deg(z, 0.9, 10.0), lat_mid - 0.9, 1e-12);
}

TEST(SafetyZones, AcrossTheAntimeridian) {
  const auto z = square(-10.0, 180.0, 1.0);  // vertices at 179 and 181 (= -179)
  EXPECT_NEAR(sd_deg(z, -10.0, 180.0), sd_deg(z, -10.0, -180.0), 1e-12);
  EXPECT_GT(sd_deg(z, -10.0, 179.5), 0.0);
  EXPECT_GT(sd_deg(z, -10.0, -179.5), 0.0);
  EXPECT_LT(sd_deg(z, -10.0, 178.0), 0.0);
  EXPECT_LT(sd_deg(z, -10.0, -178.0), 0.0);
  EXPECT_NEAR(sd_deg(z, -10.0, 179.5), sd_deg(z, -10.0, -179.5), 1e-9);  // symmetric
  EXPECT_NEAR(sd_deg(z, -10.0, 179.0), 0.0, 1e-9);                       // on the edge
  EXPECT_TRUE(safety::contains(z, -10.0 * kDeg, -179.9 * kDeg));
  EXPECT_FALSE(safety::contains(z, -10.0 * kDeg, 170.0 * kDeg));
  // Same zone given with longitudes -179 .. 179 the other way round: same values.
  safety::Zone w;
  w.polygons.push_back(safety::make_polygon({{{-11, 179}, {-11, -179}, {-9, -179}, {-9, 179}}}, "w"));
  for (double lon : {179.2, -179.7, 178.0, -177.0}) EXPECT_NEAR(sd_deg(w, -10.3, lon), sd_deg(z, -10.3, lon), 1e-12) << lon;
}

TEST(SafetyZones, AdGradientMatchesFiniteDifference) {
  const auto z = square(34.0, 127.0, 2.0);
  for (const auto& [lat, lon] : {std::pair{34.5, 127.3}, {36.7, 128.1}, {30.0, 131.0}, {34.0, 129.5}}) {
    AD la(lat * kDeg, DerivativeVector::Unit(2, 0)), lo(lon * kDeg, DerivativeVector::Unit(2, 1));
    const AD s = safety::signed_distance_rad(z, la, lo);
    const double h = 1e-7;
    const double dlat = (safety::signed_distance_rad(z, lat * kDeg + h, lon * kDeg) -
                         safety::signed_distance_rad(z, lat * kDeg - h, lon * kDeg)) / (2 * h);
    const double dlon = (safety::signed_distance_rad(z, lat * kDeg, lon * kDeg + h) -
                         safety::signed_distance_rad(z, lat * kDeg, lon * kDeg - h)) / (2 * h);
    EXPECT_NEAR(s.value(), safety::signed_distance_rad(z, lat * kDeg, lon * kDeg), 1e-15);
    EXPECT_NEAR(s.derivatives()(0), dlat, 1e-6) << lat << " " << lon;
    EXPECT_NEAR(s.derivatives()(1), dlon, 1e-6) << lat << " " << lon;
  }
}

TEST(SafetyZones, RefusesInvalidPolygons) {
  EXPECT_THROW(safety::make_polygon({{{0, 0}, {1, 1}}}, "two"), std::invalid_argument);
  EXPECT_THROW(safety::make_polygon({{{0, 0}, {1, 1}, {0, 1}, {1, 0}}}, "bow tie"), std::invalid_argument);
}

TEST(SafetyZones, MultiPolygonTakesTheNearestAndHoles) {
  safety::Zone z = square(0.0, 0.0, 1.0);
  z.polygons.push_back(square(0.0, 5.0, 1.0).polygons[0]);
  EXPECT_NEAR(sd_deg(z, 0.0, 5.5), 0.5, 1e-12);
  EXPECT_NEAR(sd_deg(z, 0.0, 2.5), -1.5, 1e-12);
  // A hole: a 4x4 deg square with a 2x2 deg hole; the point in the hole is outside by 0.5.
  safety::Zone h;
  h.polygons.push_back(safety::make_polygon({{{-2, -2}, {-2, 2}, {2, 2}, {2, -2}}, {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}}, "ring"));
  EXPECT_NEAR(sd_deg(h, 0.0, 0.5), -0.5, 1e-12);
  EXPECT_NEAR(sd_deg(h, 0.0, 1.5), 0.5, 1e-12);
}

std::string source_dir() {
  const char* s = std::getenv("LIFTOFF_SOURCE_DIR");
  return s ? s : LIFTOFF_SOURCE_DIR;
}

TEST(SafetyZones, GeoJsonAndLand) {
  const auto tmp = std::filesystem::temp_directory_path() / "liftoff_zone_test.geojson";
  std::ofstream(tmp) << R"({"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[9,-1],[11,-1],[11,1],[9,1],[9,-1]]]}})";
  const auto z = io::load_geojson_zone(tmp.string());
  EXPECT_NEAR(sd_deg(z, 0.0, 10.5), 0.5, 1e-12);
  std::filesystem::remove(tmp);
  const std::string land = source_dir() + "/third_party_data/land-50m.geojson";
  if (!std::filesystem::exists(land)) GTEST_SKIP() << "no Natural Earth data (make setup)";
  const auto& l = io::land_zone(land);
  EXPECT_GT(l.polygons.size(), 1000u);
  EXPECT_TRUE(safety::contains(l, 48.85 * kDeg, 2.35 * kDeg));     // Paris
  EXPECT_TRUE(safety::contains(l, 37.56 * kDeg, 126.98 * kDeg));   // Seoul
  EXPECT_FALSE(safety::contains(l, 30.0 * kDeg, -40.0 * kDeg));    // mid-Atlantic
  EXPECT_FALSE(safety::contains(l, 30.0 * kDeg, 126.0 * kDeg));    // East China Sea
  EXPECT_TRUE(safety::contains(l, 65.0 * kDeg, 179.5 * kDeg));     // Chukotka, west of 180
  EXPECT_TRUE(safety::contains(l, -17.8 * kDeg, 178.0 * kDeg));    // Viti Levu, Fiji
  // Jeju island's south coast is 33.2 N at 126.5 E: 33.0 N is at sea, within ~25 km of land.
  const double d = safety::signed_distance_rad(l, 33.0 * kDeg, 126.5 * kDeg) * 6378.137;
  EXPECT_LT(d, 0.0);
  EXPECT_GT(d, -30.0);
}

TEST(SafetyZones, MissionKeysLoad) {
  const std::string dir = source_dir();
  if (!std::filesystem::exists(dir + "/third_party_data/land-50m.geojson")) GTEST_SKIP();
  const io::MissionFile m = io::load_mission(dir + "/cases/kslv2-case3-zones.yaml");
  ASSERT_EQ(m.problem.safety.drop_zones.size(), 2u);
  EXPECT_EQ(m.problem.safety.drop_zones[0].object, "stage1");
  ASSERT_EQ(m.problem.safety.keep_out.size(), 1u);
  EXPECT_TRUE(m.problem.safety.keep_out[0].land);
  EXPECT_EQ(m.problem.safety.keep_out[0].phases, (std::vector<int>{3, 4}));
  EXPECT_TRUE(m.problem.safety.dispersions_given);
}

TEST(SafetyZones, BadZoneKeysFailWithFileAndLine) {
  const std::string dir = source_dir();
  std::ifstream in(dir + "/cases/kslv2-case3.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string base = ss.str();
  auto msg = [&](const std::string& extra) {
    try {
      io::parse_mission(base + extra, "bad.yaml");
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg("  keep_out:\n    - {polygon: [[0, 0], [1, 1]]}\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(msg("  keep_out:\n    - {polygon: [[0, 0], [1, 0], [1, 1]], phases: [nope]}\n").find("not a phase"), std::string::npos);
  EXPECT_NE(msg("dispersions: {density_percent: {sigma: 1, range: [0, 1]}}\n").find("not both"), std::string::npos);
  EXPECT_NE(msg("dispersions: {desnity_percent: {sigma: 1}}\n").find("bad.yaml:"), std::string::npos);
}

}  // namespace

namespace {

// The nearest-side containment against Boost.Geometry's spherical covered_by, on a reflex
// (L-shaped) polygon and on land around Korea and Japan (coastlines: many reflex vertices).
TEST(SafetyZones, ContainmentAgreesWithBoostGeometry) {
  using namespace liftoff;
  const auto L = safety::make_polygon({{{0, 0}, {0, 4}, {2, 4}, {2, 2}, {4, 2}, {4, 0}}}, "L");
  int n = 0;
  for (double la = -0.55; la < 4.6; la += 0.1)
    for (double lo = -0.55; lo < 4.6; lo += 0.1, ++n)
      ASSERT_EQ(safety::contains(L, la * constants::deg, lo * constants::deg),
                safety::contains_boost(L, la * constants::deg, lo * constants::deg)) << la << " " << lo;
  const std::string land = source_dir() + "/third_party_data/land-50m.geojson";
  if (!std::filesystem::exists(land)) GTEST_SKIP();
  const auto& l = io::land_zone(land);
  std::vector<const safety::Polygon*> near;
  for (const auto& p : l.polygons)
    if (!p.rings.empty() && std::abs(p.rings[0].vertices[0].latitude_deg - 33) < 8 &&
        std::abs(p.rings[0].vertices[0].longitude_deg - 130) < 8 && p.rings[0].edges.size() < 3000)
      near.push_back(&p);
  ASSERT_GT(near.size(), 5u);
  for (double la = 30.05; la < 36.0; la += 0.37)
    for (double lo = 125.03; lo < 136.0; lo += 0.41)
      for (const auto* p : near)
        ASSERT_EQ(safety::contains(*p, la * constants::deg, lo * constants::deg),
                  safety::contains_boost(*p, la * constants::deg, lo * constants::deg)) << la << " " << lo;
}

}  // namespace

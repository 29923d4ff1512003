// Frames and gravity against independent values.
#include <gtest/gtest.h>

#include <functional>

#include "liftoff/earth/frames.hpp"
#include "liftoff/earth/gravity.hpp"

using namespace liftoff;
constexpr double kDeg = constants::deg;

TEST(Frames, GeodeticKnownPoints) {
  const earth::EarthModel e;
  // On the equator at the prime meridian: x = a.
  auto r = earth::ecef_from_geodetic(earth::Geodetic<double>{0.0, 0.0, 0.0}, e);
  EXPECT_NEAR(r.x(), 6378137.0, 1e-6);
  // At the pole: z = b = a (1 - f) = 6356752.314245 m (WGS84 semi-minor axis).
  r = earth::ecef_from_geodetic(earth::Geodetic<double>{90.0 * kDeg, 0.0, 0.0}, e);
  EXPECT_NEAR(r.z(), 6356752.314245, 1e-5);
  // 45 deg N, 45 deg E, h = 0: N = a / sqrt(1 - e2/2); x = y = N cos45 cos45 (textbook form).
  const double e2 = e.eccentricity_squared();
  const double n = 6378137.0 / std::sqrt(1.0 - e2 * 0.5);
  r = earth::ecef_from_geodetic(earth::Geodetic<double>{45.0 * kDeg, 45.0 * kDeg, 0.0}, e);
  EXPECT_NEAR(r.x(), n * 0.5, 1e-6);
  EXPECT_NEAR(r.z(), n * (1 - e2) * std::sqrt(0.5), 1e-6);
}

TEST(Frames, GeodeticRoundTrip) {
  const earth::EarthModel e;
  for (double lat : {-89.9, -60.0, -34.4, 0.0, 12.3, 34.4, 80.0, 89.99})
    for (double h : {-100.0, 0.0, 140.0, 59e3, 300e3, 36000e3}) {
      const earth::Geodetic<double> g{lat * kDeg, 127.5 * kDeg, h};
      const auto back = earth::geodetic_from_ecef(earth::ecef_from_geodetic(g, e), e);
      EXPECT_NEAR(back.latitude_rad, g.latitude_rad, 1e-11) << lat << " " << h;
      EXPECT_NEAR(back.longitude_rad, g.longitude_rad, 1e-12);
      EXPECT_NEAR(back.altitude_m, h, 1e-4);
    }
}

TEST(Frames, EciEcefRotation) {
  const earth::EarthModel e;
  const Vec3d r(7e6, 0.0, 1e6);
  // After a quarter turn the inertial x axis lies along -y of the Earth-fixed frame.
  const double t = (constants::pi / 2) / e.rotation_rad_s;
  const Vec3d f = earth::ecef_from_eci(r, t, e);
  EXPECT_NEAR(f.x(), 0.0, 1e-6);
  EXPECT_NEAR(f.y(), -7e6, 1e-6);
  EXPECT_NEAR((earth::eci_from_ecef(f, t, e) - r).norm(), 0.0, 1e-6);
  // A point at rest on the Earth moves at omega x r in ECI.
  const Vec3d v_rel = earth::relative_velocity_eci(r, Vec3d(0.0, e.rotation_rad_s * 7e6, 0.0), e);
  EXPECT_NEAR(v_rel.norm(), 0.0, 1e-9);
}

TEST(Gravity, J2AgainstHandDerivedValue) {
  const earth::EarthModel e;
  // Over the equator at r = 7000 km: g = -GM/r^2 (1 + 1.5 J2 (a/r)^2), radial.
  const double r = 7000e3;
  const Vec3d g = earth::gravity_acceleration(Vec3d(r, 0.0, 0.0), e);
  const double expected = -e.gm_m3_s2 / (r * r) * (1.0 + 1.5 * e.j2 * std::pow(e.equatorial_radius_m / r, 2));
  EXPECT_NEAR(g.x(), expected, 1e-12);
  EXPECT_NEAR(g.y(), 0.0, 1e-15);
  // Over the pole: g = -GM/r^2 (1 - 3 J2 (a/r)^2).
  const Vec3d gp = earth::gravity_acceleration(Vec3d(0.0, 0.0, r), e);
  EXPECT_NEAR(gp.z(), -e.gm_m3_s2 / (r * r) * (1.0 - 3.0 * e.j2 * std::pow(e.equatorial_radius_m / r, 2)), 1e-12);
  // Numerical value at the equator surface: 9.814 m/s^2 gravitation (without rotation).
  EXPECT_NEAR(earth::gravity_acceleration(Vec3d(e.equatorial_radius_m, 0, 0), e).norm(), 9.8143, 1e-3);
}

// A sphere (flattening exactly 0): the geodetic conversion reduces to the spherical relations and its
// derivatives stay finite (issue 10: NaN derivatives at e^2 = 0 stopped every sphere optimisation).
TEST(Frames, SphereGeodeticHasFiniteDerivatives) {
  const earth::EarthModel s = earth::EarthModel::sphere();
  const Vec3d r(4.0e6, 3.0e6, 4.2e6);
  const auto g = earth::geodetic_from_ecef(r, s);
  EXPECT_NEAR(g.latitude_rad, std::atan2(4.2e6, 5.0e6), 1e-15);
  EXPECT_NEAR(g.altitude_m, r.norm() - s.equatorial_radius_m, 1e-6);
  Vec3<AD> ra;
  for (int i = 0; i < 3; ++i) ra(i) = AD(r(i), 3, i);
  const auto ga = earth::geodetic_from_ecef(ra, s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isfinite(ga.latitude_rad.derivatives()(i)));
    EXPECT_NEAR(ga.altitude_m.derivatives()(i), r(i) / r.norm(), 1e-12);  // d|r|/dr
  }
}

// The dynamics' height: from an ECI position at any time (the Earth turned by omega t), equal to the
// geodetic height the point was made from; and the AD cube root's derivative (1/3) x^(-2/3).
TEST(Frames, GeodeticAltitudeFromEciAnyTime) {
  const earth::EarthModel e;
  for (double lat : {-89.9, -34.4, 0.0, 34.4, 80.0})
    for (double h : {-100.0, 0.0, 140.0, 59e3, 300e3, 36000e3})
      for (double t : {0.0, 123.4, 5000.0}) {
        const Vec3d r_ecef = earth::ecef_from_geodetic(earth::Geodetic<double>{lat * kDeg, 127.5 * kDeg, h}, e);
        const Vec3d r_eci = earth::eci_from_ecef(r_ecef, t, e);
        EXPECT_NEAR(earth::geodetic_altitude(r_eci, e), h, 1e-4) << lat << " " << h << " " << t;
        EXPECT_NEAR(earth::geodetic_altitude(r_ecef, e), earth::geodetic_from_ecef(r_ecef, e).altitude_m, 1e-6);
      }
  for (double x : {0.125, 1.0, 2.5, 1e3}) {
    const AD a(x, 1, 0);
    const AD c = Eigen::cbrt(a);
    EXPECT_NEAR(c.value(), std::pow(x, 1.0 / 3.0), 1e-14 * std::pow(x, 1.0 / 3.0));
    EXPECT_NEAR(c.derivatives()(0), std::pow(x, -2.0 / 3.0) / 3.0, 1e-14 * std::pow(x, -2.0 / 3.0));
  }
}

// The height's AD overload (preaccumulation through a 2-entry AD scalar): the value of the double
// path bit for bit, and derivatives equal to the generic AD arithmetic (geodetic_from_ecef's height,
// the same Vermeille terms on the flight's AD type) and to central differences; with derivative
// vectors of 5 entries of which 3 carry r, on the ellipsoid and on the sphere, from below ground to GEO;
// on the equatorial plane (a launch from the equator) the derivatives of h = |r| - a.
TEST(Frames, GeodeticAltitudeADMatchesTheGenericArithmetic) {
  const earth::EarthModel ellipsoid, sphere = earth::EarthModel::sphere();
  for (const earth::EarthModel& e : {std::cref(ellipsoid), std::cref(sphere)})
    for (double lat : {-89.0, -34.4, 0.0, 34.4, 80.0})
      for (double h : {-100.0, 140.0, 59e3, 300e3, 36000e3}) {
        const Vec3d r = earth::ecef_from_geodetic(earth::Geodetic<double>{lat * kDeg, 127.5 * kDeg, h}, e);
        Vec3<AD> ra;
        for (int i = 0; i < 3; ++i) {
          ra(i) = AD(r(i), DerivativeVector::Zero(5));
          ra(i).derivatives()(i + 1) = 1.0;  // slots 1..3; 0 and 4 carry nothing
        }
        const AD fast = earth::geodetic_altitude(ra, e);
        const AD generic = earth::geodetic_from_ecef(ra, e).altitude_m;
        EXPECT_EQ(fast.value(), earth::geodetic_altitude(r, e)) << lat << " " << h;
        if (lat == 0.0 && &e == &ellipsoid)  // on the equatorial plane h = |r| - a, for both paths
          for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(fast.derivatives()(i + 1), r(i) / r.norm(), 1e-15);
            EXPECT_NEAR(generic.derivatives()(i + 1), r(i) / r.norm(), 1e-15);
          }
        ASSERT_EQ(fast.derivatives().size(), 5);
        EXPECT_EQ(fast.derivatives()(0), 0.0);
        EXPECT_EQ(fast.derivatives()(4), 0.0);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(fast.derivatives()(i + 1), generic.derivatives()(i + 1), 1e-13) << lat << " " << h << " " << i;
          Vec3d up = r, down = r;
          up(i) += 1.0;
          down(i) -= 1.0;
          const double fd = (earth::geodetic_altitude(up, e) - earth::geodetic_altitude(down, e)) / 2.0;
          EXPECT_NEAR(fast.derivatives()(i + 1), fd, 1e-7) << lat << " " << h << " " << i;
        }
      }
}

// Orbital elements (rv2coe) against Vallado's example, an independent coe2rv, and the documented
// conventions for undefined angles and non-elliptic orbits.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "liftoff/earth/constants.hpp"
#include "liftoff/outputs/orbital_elements.hpp"

namespace {

using liftoff::AD;
using liftoff::Vec3;
using liftoff::Vec3d;
using liftoff::outputs::OrbitalElements;
using liftoff::outputs::orbital_elements;
namespace constants = liftoff::constants;
constexpr double deg = constants::deg;
constexpr double mu = constants::wgs84_gm_m3_s2;

// Independent elements -> state (perifocal frame, then R3(-RAAN) R1(-i) R3(-argp)).
void coe2rv(double p, double e, double i, double raan, double argp, double nu, Vec3d& r,
            Vec3d& v) {
  const Vec3d r_pqw = p / (1.0 + e * std::cos(nu)) * Vec3d(std::cos(nu), std::sin(nu), 0.0);
  const Vec3d v_pqw = std::sqrt(mu / p) * Vec3d(-std::sin(nu), e + std::cos(nu), 0.0);
  const Eigen::Matrix3d q = (Eigen::AngleAxisd(raan, Vec3d::UnitZ()) *
                             Eigen::AngleAxisd(i, Vec3d::UnitX()) *
                             Eigen::AngleAxisd(argp, Vec3d::UnitZ()))
                                .toRotationMatrix();
  r = q * r_pqw;
  v = q * v_pqw;
}

// Difference of two angles, folded to [-pi, pi].
double angle_diff(double a, double b) {
  return std::remainder(a - b, 2.0 * constants::pi);
}

void expect_no_nan(const OrbitalElements<double>& el) {
  for (double x : {el.semi_major_axis_m, el.eccentricity, el.inclination_rad, el.raan_rad,
                   el.argument_of_perigee_rad, el.true_anomaly_rad, el.perigee_radius_m,
                   el.apogee_radius_m, el.semilatus_rectum_m, el.specific_energy_J_kg})
    EXPECT_FALSE(std::isnan(x));
}

void expect_angles_in_range(const OrbitalElements<double>& el) {
  for (double x : {el.raan_rad, el.argument_of_perigee_rad, el.true_anomaly_rad}) {
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 2.0 * constants::pi);
  }
}

TEST(OrbitalElements, ValladoExample2_5) {
  const Vec3d r(6524.834e3, 6862.875e3, 6448.296e3);
  const Vec3d v(4.901327e3, 5.533756e3, -1.976341e3);
  const auto el = orbital_elements(r, v, 398600.4418e9);
  // Vallado's printed answers (reference README section 8). His r and v were printed to 1 m and
  // 1 mm/s from rounded elements, which limits what can be recovered: rounding r, v by half a unit
  // moves p by +-0.004 km and a by +-0.05 km (checked by sampling), i.e. ~1e-6 relative, and the
  // angles by ~1e-3 deg. Tolerances: 1e-6 relative on p and a, and one unit of the last printed
  // digit on e and the angles (we get i = 87.8691, RAAN = 227.8983, argp = 53.3849,
  // nu = 92.3352 deg; an error in any formula or quadrant moves them by far more).
  EXPECT_NEAR(el.semilatus_rectum_m / 1e3, 11067.790, 1e-6 * 11067.790);
  EXPECT_NEAR(el.semi_major_axis_m / 1e3, 36127.343, 1e-6 * 36127.343);
  EXPECT_NEAR(el.eccentricity, 0.832853, 1e-6);
  EXPECT_NEAR(el.inclination_rad / deg, 87.870, 0.001);
  EXPECT_NEAR(el.raan_rad / deg, 227.89, 0.01);
  EXPECT_NEAR(el.argument_of_perigee_rad / deg, 53.38, 0.01);
  EXPECT_NEAR(el.true_anomaly_rad / deg, 92.335, 0.001);
  EXPECT_TRUE(el.raan_defined);
  EXPECT_TRUE(el.argument_of_perigee_defined);
  // Consistency of the derived radii.
  EXPECT_NEAR(el.perigee_radius_m, el.semi_major_axis_m * (1.0 - el.eccentricity), 1e-3);
  EXPECT_NEAR(el.apogee_radius_m, el.semi_major_axis_m * (1.0 + el.eccentricity), 1e-3);
  EXPECT_NEAR(el.specific_energy_J_kg, -398600.4418e9 / (2.0 * el.semi_major_axis_m), 1e-6);
  expect_angles_in_range(el);
}

TEST(OrbitalElements, RoundTripAgainstIndependentCoe2rv) {
  struct Case {
    double a, e, i, raan, argp, nu;
  };
  const Case cases[] = {
      {7000e3, 0.01, 51.6 * deg, 30.0 * deg, 45.0 * deg, 10.0 * deg},
      {24000e3, 0.7, 28.5 * deg, 350.0 * deg, 178.0 * deg, 200.0 * deg},
      {8000e3, 0.2, 98.7 * deg, 120.0 * deg, 300.0 * deg, 359.0 * deg},
      {9000e3, 0.3, 150.0 * deg, 250.0 * deg, 5.0 * deg, 181.0 * deg},
      {6800e3, 0.001, 89.0 * deg, 1.0 * deg, 90.0 * deg, 270.0 * deg},
  };
  for (const auto& c : cases) {
    Vec3d r, v;
    coe2rv(c.a * (1.0 - c.e * c.e), c.e, c.i, c.raan, c.argp, c.nu, r, v);
    const auto el = orbital_elements(r, v, mu);
    EXPECT_NEAR(el.semi_major_axis_m, c.a, 1e-6 * c.a);
    EXPECT_NEAR(el.eccentricity, c.e, 1e-12);
    EXPECT_NEAR(el.inclination_rad, c.i, 1e-12);
    EXPECT_NEAR(angle_diff(el.raan_rad, c.raan), 0.0, 1e-11);
    EXPECT_NEAR(angle_diff(el.argument_of_perigee_rad, c.argp), 0.0, 1e-9);
    EXPECT_NEAR(angle_diff(el.true_anomaly_rad, c.nu), 0.0, 1e-9);
    EXPECT_NEAR(el.perigee_radius_m, c.a * (1.0 - c.e), 1e-6 * c.a);
    EXPECT_NEAR(el.apogee_radius_m, c.a * (1.0 + c.e), 1e-6 * c.a);
    EXPECT_TRUE(el.raan_defined);
    EXPECT_TRUE(el.argument_of_perigee_defined);
    expect_angles_in_range(el);
  }
}

TEST(OrbitalElements, CircularInclinedGivesArgumentOfLatitude) {
  Vec3d r, v;
  coe2rv(7000e3, 0.0, 51.6 * deg, 30.0 * deg, 0.0, 100.0 * deg, r, v);
  const auto el = orbital_elements(r, v, mu);
  EXPECT_LT(el.eccentricity, 1e-9);
  EXPECT_FALSE(el.argument_of_perigee_defined);
  EXPECT_EQ(el.argument_of_perigee_rad, 0.0);
  EXPECT_TRUE(el.raan_defined);
  EXPECT_NEAR(el.raan_rad, 30.0 * deg, 1e-12);
  EXPECT_NEAR(el.inclination_rad, 51.6 * deg, 1e-12);
  EXPECT_NEAR(el.true_anomaly_rad, 100.0 * deg, 1e-12);  // argument of latitude
  EXPECT_NEAR(el.apogee_radius_m, 7000e3, 1e-3);
  EXPECT_NEAR(el.perigee_radius_m, 7000e3, 1e-3);
  // Same orbit, state past the descending node: argument of latitude 300 deg.
  coe2rv(7000e3, 0.0, 51.6 * deg, 30.0 * deg, 0.0, 300.0 * deg, r, v);
  EXPECT_NEAR(orbital_elements(r, v, mu).true_anomaly_rad, 300.0 * deg, 1e-12);
}

TEST(OrbitalElements, EquatorialEllipticGivesLongitudeOfPerigee) {
  Vec3d r, v;
  // Prograde: perigee 40 deg east of x, true anomaly 70 deg.
  coe2rv(7500e3, 0.1, 0.0, 0.0, 40.0 * deg, 70.0 * deg, r, v);
  auto el = orbital_elements(r, v, mu);
  EXPECT_LT(el.inclination_rad, 1e-9);
  EXPECT_FALSE(el.raan_defined);
  EXPECT_EQ(el.raan_rad, 0.0);
  EXPECT_TRUE(el.argument_of_perigee_defined);
  EXPECT_NEAR(el.argument_of_perigee_rad, 40.0 * deg, 1e-12);
  EXPECT_NEAR(el.true_anomaly_rad, 70.0 * deg, 1e-12);
  // The perigee direction itself is at 40 deg from x.
  Vec3d rp, vp;
  coe2rv(7500e3, 0.1, 0.0, 0.0, 40.0 * deg, 0.0, rp, vp);
  EXPECT_NEAR(std::atan2(rp.y(), rp.x()), 40.0 * deg, 1e-12);

  // Retrograde (i = 180 deg): measured from x in the direction of motion (Vallado's flip), so
  // the perigee sits at -40 deg from x seen from +z.
  coe2rv(7500e3, 0.1, constants::pi, 0.0, 40.0 * deg, 70.0 * deg, r, v);
  el = orbital_elements(r, v, mu);
  EXPECT_GT(el.inclination_rad, constants::pi - 1e-9);
  EXPECT_FALSE(el.raan_defined);
  EXPECT_NEAR(el.argument_of_perigee_rad, 40.0 * deg, 1e-12);
  EXPECT_NEAR(el.true_anomaly_rad, 70.0 * deg, 1e-12);
  coe2rv(7500e3, 0.1, constants::pi, 0.0, 40.0 * deg, 0.0, rp, vp);
  EXPECT_NEAR(std::atan2(rp.y(), rp.x()), -40.0 * deg, 1e-12);
}

TEST(OrbitalElements, CircularEquatorialGivesTrueLongitude) {
  const double rn = 42164e3;
  const double lon = 250.0 * deg;
  const Vec3d r = rn * Vec3d(std::cos(lon), std::sin(lon), 0.0);
  const Vec3d v = std::sqrt(mu / rn) * Vec3d(-std::sin(lon), std::cos(lon), 0.0);
  const auto el = orbital_elements(r, v, mu);
  EXPECT_FALSE(el.raan_defined);
  EXPECT_FALSE(el.argument_of_perigee_defined);
  EXPECT_EQ(el.raan_rad, 0.0);
  EXPECT_EQ(el.argument_of_perigee_rad, 0.0);
  EXPECT_NEAR(el.true_anomaly_rad, lon, 1e-12);
  EXPECT_NEAR(el.inclination_rad, 0.0, 1e-12);
  expect_no_nan(el);
}

TEST(OrbitalElements, PolarInclinationIs90Degrees) {
  const Vec3d r(7000e3, 0.0, 0.0);
  const Vec3d v(0.0, 0.0, 7.6e3);
  EXPECT_NEAR(liftoff::outputs::inclination(r, v), 90.0 * deg, 1e-14);
  EXPECT_NEAR(orbital_elements(r, v, mu).inclination_rad, 90.0 * deg, 1e-14);
  // Tilted polar: the inclination is 90 deg whatever the node.
  const Vec3d r2(3000e3, 4000e3, 5000e3);
  const Vec3d v2 = Vec3d(0.0, 0.0, 1.0).cross(r2).cross(r2).normalized() * 7.5e3;  // in the meridian plane
  EXPECT_NEAR(liftoff::outputs::inclination(r2, v2), 90.0 * deg, 1e-12);
}

TEST(OrbitalElements, InclinationAndFlightPathAngleFunctions) {
  Vec3d r, v;
  coe2rv(8000e3, 0.2, 63.4 * deg, 12.0 * deg, 270.0 * deg, 40.0 * deg, r, v);
  EXPECT_NEAR(liftoff::outputs::inclination(r, v), 63.4 * deg, 1e-12);
  // Flight-path angle of a conic: tan(gamma) = e sin(nu) / (1 + e cos(nu)).
  const double nu = 40.0 * deg, e = 0.2;
  EXPECT_NEAR(liftoff::outputs::flight_path_angle(r, v),
              std::atan(e * std::sin(nu) / (1.0 + e * std::cos(nu))), 1e-12);
  // Straight up and straight down.
  EXPECT_NEAR(liftoff::outputs::flight_path_angle(r, Vec3d(r.normalized() * 100.0)),
              90.0 * deg, 1e-12);
  EXPECT_NEAR(liftoff::outputs::flight_path_angle(r, Vec3d(-r.normalized() * 100.0)),
              -90.0 * deg, 1e-12);
  EXPECT_EQ(liftoff::outputs::flight_path_angle(r, Vec3d::Zero().eval()), 0.0);

  // AD derivative of the inclination w.r.t. v against central differences.
  Vec3<AD> ra, va;
  for (int k = 0; k < 3; ++k) {
    ra[k] = AD(r[k], 3, 0);
    ra[k].derivatives().setZero();
    va[k] = AD(v[k], 3, k);
  }
  const AD inc = liftoff::outputs::inclination(ra, va);
  const AD fpa = liftoff::outputs::flight_path_angle(ra, va);
  for (int k = 0; k < 3; ++k) {
    const double hstep = 1e-2;
    Vec3d vp = v, vm = v;
    vp[k] += hstep;
    vm[k] -= hstep;
    const double d_inc = (liftoff::outputs::inclination(r, vp) -
                          liftoff::outputs::inclination(r, vm)) / (2.0 * hstep);
    const double d_fpa = (liftoff::outputs::flight_path_angle(r, vp) -
                          liftoff::outputs::flight_path_angle(r, vm)) / (2.0 * hstep);
    EXPECT_NEAR(inc.derivatives()[k], d_inc, 1e-6 * std::abs(d_inc) + 1e-14);
    EXPECT_NEAR(fpa.derivatives()[k], d_fpa, 1e-6 * std::abs(d_fpa) + 1e-14);
  }
}

TEST(OrbitalElements, HyperbolicOrbitConventions) {
  const double a = -20000e3, e = 1.5;
  Vec3d r, v;
  coe2rv(a * (1.0 - e * e), e, 30.0 * deg, 60.0 * deg, 80.0 * deg, 45.0 * deg, r, v);
  const auto el = orbital_elements(r, v, mu);
  EXPECT_GT(el.specific_energy_J_kg, 0.0);
  EXPECT_NEAR(el.semi_major_axis_m, a, 1e-6 * std::abs(a));
  EXPECT_LT(el.semi_major_axis_m, 0.0);
  EXPECT_NEAR(el.eccentricity, e, 1e-12);
  EXPECT_TRUE(std::isinf(el.apogee_radius_m) && el.apogee_radius_m > 0.0);
  EXPECT_NEAR(el.perigee_radius_m, a * (1.0 - e), 1e-3);
  EXPECT_NEAR(el.true_anomaly_rad, 45.0 * deg, 1e-12);
  EXPECT_NEAR(el.argument_of_perigee_rad, 80.0 * deg, 1e-12);
  expect_no_nan(el);
}

TEST(OrbitalElements, ParabolicAndDegenerateStatesGiveNoNaN) {
  // Parabolic: escape speed exactly (energy may round to a tiny number of either sign).
  const Vec3d r(7000e3, 0.0, 0.0);
  const Vec3d v(0.0, std::sqrt(2.0 * mu / 7000e3), 0.0);
  auto el = orbital_elements(r, v, mu);
  EXPECT_NEAR(el.eccentricity, 1.0, 1e-12);
  EXPECT_TRUE(std::isinf(el.apogee_radius_m) || el.apogee_radius_m > 1e12);
  expect_no_nan(el);
  // Rectilinear (zero angular momentum) and zero velocity.
  el = orbital_elements(r, Vec3d(3000.0, 0.0, 0.0), mu);
  expect_no_nan(el);
  EXPECT_NEAR(el.eccentricity, 1.0, 1e-12);
  el = orbital_elements(r, Vec3d::Zero().eval(), mu);
  expect_no_nan(el);
  // AD through an exactly circular equatorial orbit: values finite.
  Vec3<AD> ra, va;
  const double vc = std::sqrt(mu / 7000e3);
  for (int k = 0; k < 3; ++k) {
    ra[k] = AD(r[k], 6, k);
    va[k] = AD(k == 1 ? vc : 0.0, 6, 3 + k);
  }
  const auto ela = orbital_elements(ra, va, mu);
  EXPECT_FALSE(std::isnan(ela.eccentricity.value()));
  EXPECT_FALSE(std::isnan(ela.true_anomaly_rad.value()));
  EXPECT_NEAR(ela.semi_major_axis_m.value(), 7000e3, 1e-3);
}

}  // namespace

// Instantaneous impact point: the analytic algorithm against an independent numerical
// propagation (Dormand-Prince, root-refined ground crossing), the no-impact cases, the ellipsoid
// variant, and AD derivatives against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/outputs/impact_point.hpp"
#include "liftoff/outputs/numerical_iip.hpp"

namespace {

using liftoff::AD;
using liftoff::Vec3;
using liftoff::Vec3d;
using liftoff::earth::EarthModel;
using liftoff::outputs::analytic_iip;
using liftoff::outputs::analytic_iip_ellipsoid;
using liftoff::outputs::ImpactPoint;
using liftoff::outputs::numerical_iip;
namespace earth = liftoff::earth;
namespace constants = liftoff::constants;
constexpr double deg = constants::deg;

// A burn-out-like state: geodetic position, inertial speed, flight-path angle and azimuth of the
// inertial velocity in the local east-north-up frame, at time t since lift-off.
struct Burnout {
  double lat_deg, lon_deg, alt_m, speed_m_s, gamma_deg, azimuth_deg, t_s;
};

void make_state(const Burnout& s, const EarthModel& e, Vec3d& r, Vec3d& v) {
  const earth::Geodetic<double> g{s.lat_deg * deg, s.lon_deg * deg, s.alt_m};
  const Vec3d r_ecef = earth::ecef_from_geodetic(g, e);
  const auto b = earth::enu_basis(s.lat_deg * deg, s.lon_deg * deg);
  const double gm = s.gamma_deg * deg, az = s.azimuth_deg * deg;
  const Vec3d dir = std::cos(gm) * (std::sin(az) * b.east + std::cos(az) * b.north) +
                    std::sin(gm) * b.up;
  r = earth::eci_from_ecef(r_ecef, s.t_s, e);
  v = earth::eci_from_ecef(Vec3d(s.speed_m_s * dir), s.t_s, e);  // a rotation of the vector
}

EarthModel wgs84_no_j2() {
  EarthModel e = EarthModel::wgs84();
  e.j2 = 0.0;
  return e;
}

// Ground point of an impact (latitude geocentric on a sphere, geodetic on the ellipsoid).
Vec3d ground_point(const ImpactPoint<double>& p, const EarthModel& e, double alt = 0.0) {
  return earth::ecef_from_geodetic(earth::Geodetic<double>{p.latitude_rad, p.longitude_rad, alt}, e);
}

const std::vector<Burnout>& sub_orbital_cases() {
  static const std::vector<Burnout> cases = {
      {34.43, 127.53, 60e3, 2000.0, 30.0, 90.0, 120.0},     // stage-1 burn-out like
      {34.43, 127.53, 200e3, 5000.0, 20.0, 170.0, 300.0},   // southward
      {34.43, 127.53, 250e3, 6500.0, 10.0, 90.0, 400.0},
      {34.43, 127.53, 250e3, 7300.0, 5.0, 90.0, 400.0},     // phi ~ 85 deg
      {10.0, -50.0, 200e3, 7700.0, 1.0, 60.0, 500.0},        // phi ~ 147 deg
      {-20.0, 30.0, 150e3, 3000.0, -20.0, 45.0, 200.0},      // descending
      {60.0, 0.0, 100e3, 1000.0, 80.0, 0.0, 50.0},           // near vertical
      {0.0, 0.0, 250e3, 7600.0, 0.5, 270.0, 500.0},          // westward, phi ~ 99 deg
      {5.0, 175.0, 200e3, 7730.0, 1.0, 90.0, 600.0},         // phi > 180 deg, crosses the date line
      {-45.0, -120.0, 250e3, 8000.0, -10.0, 200.0, 450.0},   // horizontal speed above circular
  };
  return cases;
}

TEST(AnalyticIip, MatchesNumericalPropagationOnSphere) {
  const EarthModel e = EarthModel::sphere();
  const double a = e.equatorial_radius_m;
  double max_phi = 0.0, max_dist = 0.0, max_dt = 0.0;
  bool saw_c2_positive = false;
  for (const auto& c : sub_orbital_cases()) {
    Vec3d r, v;
    make_state(c, e, r, v);
    const auto an = analytic_iip(r, v, c.t_s, e, a);
    const auto nu = numerical_iip(r, v, c.t_s, e);
    ASSERT_TRUE(an.has_value()) << c.alt_m << " " << c.speed_m_s;
    ASSERT_TRUE(nu.has_value()) << c.alt_m << " " << c.speed_m_s;
    const double dist = (ground_point(*an, e) - ground_point(*nu, e)).norm();
    EXPECT_LT(dist, 1.0) << "phi " << an->central_angle_rad / deg;
    EXPECT_NEAR(an->time_to_impact_s, nu->time_to_impact_s, 0.01);
    EXPECT_NEAR(an->central_angle_rad, nu->central_angle_rad, 1.0 / a);
    EXPECT_LT((an->u_impact_eci - nu->u_impact_eci).norm() * a, 1.0);
    EXPECT_NEAR(an->u_impact_eci.norm(), 1.0, 1e-14);
    EXPECT_GT(an->longitude_rad, -constants::pi);
    EXPECT_LE(an->longitude_rad, constants::pi);
    max_phi = std::max(max_phi, an->central_angle_rad);
    max_dist = std::max(max_dist, dist);
    max_dt = std::max(max_dt, std::abs(an->time_to_impact_s - nu->time_to_impact_s));
    const double vh2 = r.cross(v).squaredNorm() / r.squaredNorm();
    if (vh2 > e.gm_m3_s2 / r.norm()) saw_c2_positive = true;
  }
  EXPECT_GT(max_phi, constants::pi);  // the set covers phi > 90 deg and > 180 deg
  EXPECT_TRUE(saw_c2_positive);       // and a state with c2 > 0
  std::printf("[ measured ] analytic vs numerical, sphere: max ground distance %.3g m, max |dt| %.3g s\n",
              max_dist, max_dt);
}

TEST(AnalyticIip, ImpactAltitudeMatchesNumerical) {
  const EarthModel e = EarthModel::sphere();
  const double h = 10e3;
  liftoff::outputs::NumericalIipOptions opt;
  opt.impact_altitude_m = h;
  for (const auto& c : sub_orbital_cases()) {
    Vec3d r, v;
    make_state(c, e, r, v);
    const auto an = analytic_iip(r, v, c.t_s, e, e.equatorial_radius_m + h);
    const auto nu = numerical_iip(r, v, c.t_s, e, opt);
    ASSERT_TRUE(an && nu);
    EXPECT_LT((ground_point(*an, e, h) - ground_point(*nu, e, h)).norm(), 1.0);
    EXPECT_NEAR(an->time_to_impact_s, nu->time_to_impact_s, 0.01);
  }
}

TEST(AnalyticIip, LongitudeFollowsEarthRotation) {
  // Same inertial state given at a later time since lift-off: same inertial impact, the Earth has
  // turned by omega * dt more, so the Earth-fixed longitude is smaller by omega * dt.
  const EarthModel e = EarthModel::sphere();
  Vec3d r, v;
  make_state(sub_orbital_cases()[2], e, r, v);
  const auto p0 = analytic_iip(r, v, 0.0, e, e.equatorial_radius_m);
  const auto p1 = analytic_iip(r, v, 1000.0, e, e.equatorial_radius_m);
  ASSERT_TRUE(p0 && p1);
  EXPECT_NEAR(std::remainder(p0->longitude_rad - p1->longitude_rad, 2.0 * constants::pi),
              e.rotation_rad_s * 1000.0, 1e-12);
  EXPECT_DOUBLE_EQ(p0->latitude_rad, p1->latitude_rad);
  // Zero rotation: the longitude is the inertial one.
  EarthModel still = e;
  still.rotation_rad_s = 0.0;
  const auto ps = analytic_iip(r, v, 1000.0, still, e.equatorial_radius_m);
  EXPECT_NEAR(ps->longitude_rad, std::atan2(ps->u_impact_eci.y(), ps->u_impact_eci.x()), 1e-15);
}

TEST(AnalyticIip, NoImpactGivesNullopt) {
  const EarthModel e = EarthModel::sphere();
  const double a = e.equatorial_radius_m;
  // Circular orbit at 300 km.
  const double r0 = a + 300e3;
  const Vec3d r(r0, 0.0, 0.0);
  const Vec3d v(0.0, std::sqrt(e.gm_m3_s2 / r0) * std::cos(0.5), std::sqrt(e.gm_m3_s2 / r0) * std::sin(0.5));
  EXPECT_FALSE(analytic_iip(r, v, 0.0, e, a).has_value());
  EXPECT_FALSE(analytic_iip_ellipsoid(r, v, 0.0, EarthModel::wgs84()).has_value());
  EXPECT_FALSE(numerical_iip(r, v, 0.0, e).has_value());
  // Elliptic orbit with perigee 150 km above the ground, given at apogee.
  const double rp = a + 150e3, ra = a + 2000e3;
  const double va = std::sqrt(2.0 * e.gm_m3_s2 * rp / (ra * (ra + rp)));
  EXPECT_FALSE(analytic_iip(Vec3d(ra, 0, 0), Vec3d(0, va, 0), 0.0, e, a).has_value());
  EXPECT_FALSE(numerical_iip(Vec3d(ra, 0, 0), Vec3d(0, va, 0), 0.0, e).has_value());
  // ... but it does come down to a sphere above its perigee.
  EXPECT_TRUE(analytic_iip(Vec3d(ra, 0, 0), Vec3d(0, va, 0), 0.0, e, a + 200e3).has_value());
  // Escape speed (L >= 2), even when descending.
  const double ve = std::sqrt(2.0 * e.gm_m3_s2 / r0);
  EXPECT_FALSE(analytic_iip(r, Vec3d(-0.5 * ve, 0.9 * ve, 0.0), 0.0, e, a).has_value());
  // Below the impact surface.
  EXPECT_FALSE(analytic_iip(Vec3d(a - 1.0, 0, 0), Vec3d(100.0, 2000.0, 0.0), 0.0, e, a).has_value());
  EXPECT_FALSE(numerical_iip(Vec3d(a - 1.0, 0, 0), Vec3d(100.0, 2000.0, 0.0), 0.0, e).has_value());
  // Purely radial motion (zero angular momentum): documented as no IIP from the analytic form.
  EXPECT_FALSE(analytic_iip(Vec3d(0, 0, a + 1e5), Vec3d(0, 0, 1000.0), 0.0, e, a).has_value());
}

TEST(AnalyticIip, EllipsoidVariantMatchesNumericalOnWgs84) {
  const EarthModel e = wgs84_no_j2();
  double max_dist = 0.0, max_dt = 0.0, max_sphere_err = 0.0;
  for (const auto& c : sub_orbital_cases()) {
    Vec3d r, v;
    make_state(c, e, r, v);
    const auto an = analytic_iip_ellipsoid(r, v, c.t_s, e);
    const auto nu = numerical_iip(r, v, c.t_s, e);
    ASSERT_TRUE(an && nu);
    const double dist = (ground_point(*an, e) - ground_point(*nu, e)).norm();
    // At the measured accuracy (issue 25): 0.134 m and 1.6e-5 s at most over these cases (printed below,
    // 2026-12-22). The margin (0.5 m, 1e-4 s) allows another libm's or compiler's rounding in the
    // adaptive integrator's steps; a regression of either model shows as metres.
    EXPECT_LT(dist, 0.5);
    EXPECT_NEAR(an->time_to_impact_s, nu->time_to_impact_s, 1e-4);
    max_dist = std::max(max_dist, dist);
    max_dt = std::max(max_dt, std::abs(an->time_to_impact_s - nu->time_to_impact_s));
    // The sphere of radius a with geocentric latitude: how far off the ellipsoid would be.
    const auto sph = analytic_iip(r, v, c.t_s, e, e.equatorial_radius_m);
    ASSERT_TRUE(sph);
    max_sphere_err = std::max(max_sphere_err, (ground_point(*sph, e) - ground_point(*nu, e)).norm());
  }
  EXPECT_GT(max_sphere_err, 5e3);  // so the comparison above is a real test of the ellipsoid R
  std::printf("[ measured ] ellipsoid analytic vs numerical, WGS84: max ground distance %.3g m, "
              "max |dt| %.3g s (sphere of radius a: %.3g m)\n", max_dist, max_dt, max_sphere_err);
}

TEST(AnalyticIip, EllipsoidVariantOnSphereEqualsSphericalOne) {
  const EarthModel e = EarthModel::sphere();
  for (const auto& c : sub_orbital_cases()) {
    Vec3d r, v;
    make_state(c, e, r, v);
    const auto p1 = analytic_iip(r, v, c.t_s, e, e.equatorial_radius_m);
    const auto p2 = analytic_iip_ellipsoid(r, v, c.t_s, e);
    ASSERT_TRUE(p1 && p2);
    EXPECT_NEAR(p1->latitude_rad, p2->latitude_rad, 1e-12);
    EXPECT_NEAR(p1->longitude_rad, p2->longitude_rad, 1e-12);
    EXPECT_NEAR(p1->time_to_impact_s, p2->time_to_impact_s, 1e-9);
  }
}

TEST(NumericalIip, J2AndDragCallbackChangeTheImpact) {
  const EarthModel e = EarthModel::wgs84();
  Vec3d r, v;
  make_state(sub_orbital_cases()[2], e, r, v);
  const auto no_j2 = numerical_iip(r, v, 400.0, wgs84_no_j2());
  const auto j2 = numerical_iip(r, v, 400.0, e);
  ASSERT_TRUE(no_j2 && j2);
  const double dj2 = (ground_point(*j2, e) - ground_point(*no_j2, e)).norm();
  EXPECT_GT(dj2, 100.0);   // J2 moves a ~50 deg range by kilometres
  EXPECT_LT(dj2, 50e3);
  // A drag-like deceleration shortens the range; a zero callback changes nothing.
  liftoff::outputs::NumericalIipOptions opt;
  opt.extra_acceleration = [](const Vec3d&, const Vec3d&, double) { return Vec3d::Zero().eval(); };
  const auto zero = numerical_iip(r, v, 400.0, e, opt);
  ASSERT_TRUE(zero);
  EXPECT_NEAR(zero->time_to_impact_s, j2->time_to_impact_s, 1e-9);
  opt.extra_acceleration = [&](const Vec3d& rr, const Vec3d& vv, double) {
    const Vec3d vrel = earth::relative_velocity_eci(rr, vv, e);
    return Vec3d(-1e-7 * vrel.norm() * vrel);
  };
  const auto drag = numerical_iip(r, v, 400.0, e, opt);
  ASSERT_TRUE(drag);
  EXPECT_LT(drag->central_angle_rad, j2->central_angle_rad);
}

// AD derivatives of the analytic IIP against central differences of the double version.
template <class F>
void check_derivatives(F iip, const Vec3d& r, const Vec3d& v, double t) {
  Vec3<AD> ra, va;
  const int n = 7;
  for (int k = 0; k < 3; ++k) {
    ra[k] = AD(r[k], n, k);
    va[k] = AD(v[k], n, 3 + k);
  }
  const AD ta(t, n, 6);
  const auto pa = iip(ra, va, ta);
  ASSERT_TRUE(pa.has_value());
  const auto p0 = iip(r, v, t);
  ASSERT_TRUE(p0.has_value());
  EXPECT_NEAR(pa->latitude_rad.value(), p0->latitude_rad, 1e-12);
  EXPECT_NEAR(pa->longitude_rad.value(), p0->longitude_rad, 1e-12);
  const double steps[7] = {1.0, 1.0, 1.0, 1e-2, 1e-2, 1e-2, 1e-2};  // [m], [m/s], [s]
  for (int k = 0; k < n; ++k) {
    Vec3d rp = r, rm = r, vp = v, vm = v;
    double tp = t, tm = t;
    const double hs = steps[k];
    if (k < 3) { rp[k] += hs; rm[k] -= hs; }
    else if (k < 6) { vp[k - 3] += hs; vm[k - 3] -= hs; }
    else { tp += hs; tm -= hs; }
    const auto pp = iip(rp, vp, tp), pm = iip(rm, vm, tm);
    ASSERT_TRUE(pp && pm);
    const double d_lat = (pp->latitude_rad - pm->latitude_rad) / (2.0 * hs);
    const double d_lon =
        std::remainder(pp->longitude_rad - pm->longitude_rad, 2.0 * constants::pi) / (2.0 * hs);
    const double d_tof = (pp->time_to_impact_s - pm->time_to_impact_s) / (2.0 * hs);
    EXPECT_NEAR(pa->latitude_rad.derivatives()[k], d_lat, 1e-6 * std::abs(d_lat) + 1e-13) << k;
    EXPECT_NEAR(pa->longitude_rad.derivatives()[k], d_lon, 1e-6 * std::abs(d_lon) + 1e-13) << k;
    EXPECT_NEAR(pa->time_to_impact_s.derivatives()[k], d_tof, 1e-6 * std::abs(d_tof) + 1e-9) << k;
    if (k >= 3 && k < 6) {  // the velocity derivatives are the ones the optimizer leans on
      EXPECT_GT(std::abs(d_lat) + std::abs(d_lon), 1e-9);
    }
  }
}

TEST(AnalyticIip, DerivativesMatchFiniteDifferences) {
  const EarthModel sphere = EarthModel::sphere();
  const EarthModel wgs = EarthModel::wgs84();
  for (std::size_t i : {0u, 2u, 4u, 5u, 8u, 9u}) {
    const Burnout& c = sub_orbital_cases()[i];
    Vec3d r, v;
    make_state(c, wgs, r, v);
    SCOPED_TRACE(i);
    check_derivatives(
        [&](const auto& rr, const auto& vv, const auto& tt) {
          return analytic_iip(rr, vv, tt, sphere, sphere.equatorial_radius_m);
        },
        r, v, c.t_s);
    check_derivatives(
        [&](const auto& rr, const auto& vv, const auto& tt) {
          return analytic_iip_ellipsoid(rr, vv, tt, wgs);
        },
        r, v, c.t_s);
  }
}

}  // namespace

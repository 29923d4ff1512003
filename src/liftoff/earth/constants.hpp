#pragma once
// Physical constants, each with its source. SI units throughout.
namespace liftoff::constants {

// WGS84 (NIMA TR8350.2, 3rd ed.)
inline constexpr double wgs84_a_m = 6378137.0;                      // equatorial radius [m]
inline constexpr double wgs84_inv_flattening = 298.257223563;       // 1/f [-]
inline constexpr double wgs84_gm_m3_s2 = 3.986004418e14;            // GM [m^3/s^2]
inline constexpr double earth_rotation_rad_s = 7.2921151467e-5;     // omega_E [rad/s] (IERS value)
inline constexpr double earth_j2 = 1.08262668e-3;                    // J2 [-] (EGM96)

// Standard gravity, used for Isp <-> v_ex and in US76 (U.S. Standard Atmosphere 1976)
inline constexpr double g0_m_s2 = 9.80665;                           // [m/s^2]

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double deg = pi / 180.0;                            // [rad/deg]

}  // namespace liftoff::constants

# Betts' Delta III launch: a four-phase ascent benchmark with a published optimum.
# Source: J. T. Betts, Practical Methods for Optimal Control and Estimation Using Nonlinear
#   Programming, 2nd ed., SIAM, 2010, example "Delta III launch vehicle" (after Benson 2005,
#   GPOPS); the same data in PSOPT's example examples/launch/launch.cxx (github PSOPT/psopt).
# Published optimum (Betts 2010, as quoted by GPOPS-II and PSOPT users): final mass
#   7529.712412 kg, total burn time 924.139 s (yapss, another collocation code, gets 7529.712287 kg).
# Model of the benchmark and how it is written here:
#   - Earth: sphere, R = 6,378,145 m, mu = 3.986012e14 m^3/s^2, omega = 7.29211585e-5 rad/s,
#     point-mass gravity (earth.model: sphere, j2 0).
#   - Atmosphere: rho = 1.225 exp(-h / 7200 m), turning with the Earth (our exponential model).
#   - Drag on the whole stack: C_D = 0.5 constant, S = 4 pi m^2 in every phase (the lowest stage
#     carries the drag in our model and the strap-ons none: both stages get S = 4 pi, C_D = 0.5).
#   - Thrust constant, the same at every altitude (no exit-area term: nozzle_exit_area_m2 0);
#     mass flow = propellant / burn time: solids 17,010 kg in 75.2 s, 628.5 kN each; first stage
#     95,550 kg in 261 s, 1,083.1 kN; second stage 16,820 kg in 700 s (at most), 110.094 kN.
#   - Masses: solid 19,290 kg total (2,280 kg dry), first stage 104,380 kg (8,830 dry), second
#     stage 19,300 kg (2,480 dry), payload 4,164 kg; lift-off 301,454 kg.
#   - Phases: 6 solids + first stage, 0-75.2 s (the six drop); 3 air-lit solids + first stage,
#     75.2-150.4 s (the three drop); first stage alone to 261 s (drops); second stage, free
#     cut-off, at most 961 s.
#   - Lift-off from geocentric latitude 28.5 deg, longitude 0 (the ECI x axis at t = 0) at rest
#     on the rotating Earth, altitude 0 above the sphere.
#   - Target: a = 24,361.140 km, e = 0.7308, i = 28.5 deg, RAAN = 269.8 deg, argument of perigee
#     130.5 deg; true anomaly free. Objective: maximum final mass.
#   - The thrust direction is free (a unit vector at every collocation node, free at t = 0 too);
#     here pitch and yaw are linear between 20 nodes per phase (multiple shooting: a segment per
#     node interval), continuous across the phases. Our attitude starts vertical at lift-off: a
#     0.2 s "lift-off kick" phase turns it to the optimizer's first node (Betts' optimum pitches
#     about 70 deg from t = 0; started vertical with the first node 3.8 s later the optimum was
#     2.7 kg lighter). The second-stage burn is two phases (300 s fixed, then free) only to give
#     it 40 nodes (the loader allows at most 20 per phase).
# Result (docs/validation.md, "Published-optimum benchmark"): 7529.4885 kg, 0.0030 % below the
#   published figure; tests/benchmarks/delta3_betts.sh holds it within 0.01 %.
# yaml-language-server: $schema=../../schema/mission.schema.json
name: Betts Delta III launch (four phases, published optimum 7529.712412 kg)

earth: {model: sphere, equatorial_radius_m: 6378145, gm_m3_s2: 3.986012e+14, rotation_rad_s: 7.29211585e-5}
atmosphere: {model: exponential, density_sea_level_kg_m3: 1.225, scale_height_m: 7200}
launch_site: {latitude_deg: 28.5, longitude_deg: 0, altitude_m: 0}

vehicle:
  payload_mass_kg: 4164
  stages:
    - name: stage1
      exhaust_velocity_m_s: 2958.546310832025   # 1,083.1 kN / mass flow
      mass_flow_kg_s: 366.0919540229885   # 95,550 kg / 261 s
      structural_mass_kg: 8830
      propellant_mass_kg: 95550
      reference_area_m2: 12.566370614359172  # 4 pi
      drag_coefficient: 0.5
    - name: stage2
      exhaust_velocity_m_s: 4581.79548156956    # 110.094 kN / mass flow
      mass_flow_kg_s: 24.02857142857143  # 16,820 kg / 700 s
      structural_mass_kg: 2480
      propellant_mass_kg: 16820
      reference_area_m2: 12.566370614359172
      drag_coefficient: 0.5
  boosters:
    - name: solids_ground
      count: 6
      exhaust_velocity_m_s: 2778.553791887125   # 628.5 kN / mass flow
      mass_flow_kg_s: 226.19680851063828   # 17,010 kg / 75.2 s
      structural_mass_kg: 2280
      propellant_mass_kg: 17010
    - name: solids_air
      count: 3
      exhaust_velocity_m_s: 2778.553791887125   # 628.5 kN / mass flow
      mass_flow_kg_s: 226.19680851063828
      structural_mass_kg: 2280
      propellant_mass_kg: 17010

flight:
  - phase: lift-off kick
    burn: [stage1, solids_ground]
    duration_s: 0.2
    steering: {pitch_deg: [70], yaw_deg: [90]}
  - phase: six solids and stage 1
    burn: [stage1, solids_ground]
    until: burnout solids_ground
    steering: {pitch_deg: [87.7, 85.5, 83.3, 81.1, 78.9, 76.7, 74.5, 72.3, 70.1, 67.9, 65.7, 63.5, 61.3, 59.1, 57, 54.8, 52.6, 50.4, 48.2, 46], yaw_deg: [90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90]}
    events: [separate solids_ground]
  - phase: three solids and stage 1
    burn: [stage1, solids_air]
    until: burnout solids_air
    steering: {pitch_deg: [45, 44, 43, 42, 41, 40, 39, 38, 37, 36, 35, 34, 33, 32, 31, 30, 29, 28, 27, 26], yaw_deg: [90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90]}
    events: [separate solids_air]
  - phase: stage 1
    burn: [stage1]
    until: burnout
    steering: {pitch_deg: [25.3, 24.6, 23.9, 23.2, 22.5, 21.8, 21.1, 20.4, 19.7, 19, 18.3, 17.6, 16.9, 16.2, 15.5, 14.8, 14.1, 13.4, 12.7, 12], yaw_deg: [90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90, 90]}
    events: [separate stage1]
  - phase: stage 2, first part
    burn: [stage2]
    duration_s: 300
    steering: {pitch_deg: [20.2, 19.4, 18.6, 17.8, 17, 16.2, 15.4, 14.6, 13.8, 13, 12.2, 11.4, 10.6, 9.8, 9, 8.2, 7.4, 6.6, 5.8, 5], yaw_deg: [91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91]}
  - phase: stage 2
    burn: [stage2]
    free_duration_s: 363
    steering: {pitch_deg: [4.3, 3.7, 3, 2.4, 1.8, 1.1, 0.5, -0.2, -0.8, -1.5, -2.1, -2.8, -3.5, -4.1, -4.8, -5.4, -6, -6.7, -7.3, -8], yaw_deg: [91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91, 91]}

optimize:
  objective: max_final_mass
  tolerance: 1.0e-6
  transcription: multiple_shooting
  pitch_bounds_deg: [-90, 90]
  target_orbit: {semi_major_axis_km: 24361.140, eccentricity: 0.7308, inclination_deg: 28.5,
                 raan_deg: 269.8, argument_of_perigee_deg: 130.5}

# Betts' Delta III launch as single shooting could state it: at most 5 steering nodes per phase
# (single shooting's 48-variable cap), otherwise cases/benchmarks/delta3-betts.yaml (data and source
# there). Kept to measure how far from the published optimum (7529.712412 kg) the old formulation
# lands and how long it takes (docs/validation.md, "Published-optimum benchmark").
# yaml-language-server: $schema=../../schema/mission.schema.json
name: Betts Delta III launch, single shooting with 5 nodes per phase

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
    steering: {pitch_deg: [65.2, 60.4, 55.6, 50.8, 46.0], yaw_deg: [90, 90, 90, 90, 90]}
    events: [separate solids_ground]
  - phase: three solids and stage 1
    burn: [stage1, solids_air]
    until: burnout solids_air
    steering: {pitch_deg: [42.0, 38.0, 34.0, 30.0, 26.0], yaw_deg: [90, 90, 90, 90, 90]}
    events: [separate solids_air]
  - phase: stage 1
    burn: [stage1]
    until: burnout
    steering: {pitch_deg: [23.2, 20.4, 17.6, 14.8, 12.0], yaw_deg: [90, 90, 90, 90, 90]}
    events: [separate stage1]
  - phase: stage 2
    burn: [stage2]
    free_duration_s: 663
    steering: {pitch_deg: [8.9, 5.8, 1.5, -3.3, -8.0], yaw_deg: [91, 91, 91, 91, 91]}

optimize:
  objective: max_final_mass
  tolerance: 1.0e-6
  transcription: single_shooting
  pitch_bounds_deg: [-90, 90]
  target_orbit: {semi_major_axis_km: 24361.140, eccentricity: 0.7308, inclination_deg: 28.5,
                 raan_deg: 269.8, argument_of_perigee_deg: 130.5}

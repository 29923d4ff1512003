# A southward dog-leg from Naro Space Center to a sun-synchronous orbit (issue 31): the paper's
# KSLV-II vehicle (Case I: Ko et al., Table 2; docs/reference-facts.md) to 500 km at 97.4 deg
# (sun-synchronous at 500 km: the J2 nodal regression equal to the Sun's 0.9856 deg/day, cos i = -(a / 12,352 km)^3.5), launched
# south. SSO is directly reachable from 34.2 deg geocentric (azimuth about 190 deg, over the East
# China Sea towards Taiwan); here stage 1 must fall no further east than 128.3 deg E (as Case III)
# and stage 2 no further west than 124.5 deg E, east of the direct track: the vehicle flies
# south first and yaws west later, the dog-leg the Nuri launches fly around Japan and the Philippines.
# The impact limits are this case's assumptions, not KARI's.
# yaml-language-server: $schema=../schema/mission.schema.json
name: KSLV-II-like, Naro to 500 km SSO (97.4 deg), southward dog-leg

launch_site: {latitude_deg: 34.43, longitude_deg: 127.53, altitude_m: 140}   # Naro Space Center

vehicle:
  payload_mass_kg: 1500             # assumed (Nuri: about 1.5 t to SSO)
  fairing: {name: fairing, mass_kg: 900}
  stages:
    - name: stage1
      exhaust_velocity_m_s: 2923
      mass_flow_kg_s: 1017
      nozzle_exit_area_m2: 3.6
      structural_mass_kg: 14900
      propellant_mass_kg: 128200
      reference_area_m2: 9.6          # 3.5 m diameter
      drag:                           # M-V launcher shape mapped onto the paper's "0.35 - 1.1" (our assumption)
        mach: [0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0]
        cd:   [0.28, 0.28, 0.28, 0.29, 0.35, 0.64, 0.67, 0.69, 0.66, 0.62, 0.58, 0.55, 0.48, 0.42, 0.38, 0.355, 0.33]
        scale_to: [0.35, 1.1]
    - name: stage2
      exhaust_velocity_m_s: 3093
      mass_flow_kg_s: 240
      nozzle_exit_area_m2: 0.9
      structural_mass_kg: 5300
      propellant_mass_kg: 36600
      reference_area_m2: 5.3          # 2.6 m diameter
      drag:
        mach: [0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0]
        cd:   [0.28, 0.28, 0.28, 0.29, 0.35, 0.64, 0.67, 0.69, 0.66, 0.62, 0.58, 0.55, 0.48, 0.42, 0.38, 0.355, 0.33]
        scale_to: [0.35, 1.1]
    - name: stage3
      exhaust_velocity_m_s: 3188
      mass_flow_kg_s: 21.5
      nozzle_exit_area_m2: 0.2
      structural_mass_kg: 1800
      propellant_mass_kg: 10800
      reference_area_m2: 5.3
      drag_coefficient: 0.0           # flies above the atmosphere (Table 2: "-")

flight:
  - phase: vertical rise
    burn: [stage1]
    duration_s: 10
    steering: vertical
  - phase: pitch-over
    burn: [stage1]
    duration_s: 15
    steering: {nodes: 1}
  - phase: gravity turn
    burn: [stage1]
    until: burnout
    steering: gravity_turn
    events: [separate stage1]
  - phase: stage-2 burn, fairing on
    burn: [stage2]
    duration_s: 60
    steering: {nodes: 2}
    events: [jettison fairing]
  - phase: stage-2 burn
    burn: [stage2]
    until: burnout
    steering: {nodes: 2}
    events: [separate stage2]
  - phase: stage-3 burn
    burn: [stage3]
    until: burnout
    steering: {nodes: 3}

optimize:
  gravity_turn_start: free      # as Case III (the paper's formulation)
  objective: min_liftoff_mass
  size: [stage1, stage2, stage3]
  launch_direction: south
  target_orbit: {altitude_km: 500, flight_path_angle_deg: 0, circular: true, inclination_deg: 97.4}
  impact_points:
    - {object: stage1, longitude_deg: {max: 128.3}}
    - {object: stage2, longitude_deg: {min: 124.5}}

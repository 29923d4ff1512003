# expect: optimize.target_orbit.inclination_deg: cannot be reached from geocentric latitude 34.22 deg with these stages
# A retrograde 170 deg orbit from Naro (directly reachable: up to 145.8 deg) with two heavy stages (issue 31).
name: KSLV-II Case I (gravity turn), simultaneous design

launch_site: {latitude_deg: 34.4, longitude_deg: 127.5, altitude_m: 140}   # Naro Space Center

vehicle:
  payload_mass_kg: 3000
  fairing: {name: fairing, mass_kg: 900}
  stages:
    - name: stage1
      exhaust_velocity_m_s: 2923
      mass_flow_kg_s: 1017
      nozzle_exit_area_m2: 3.6
      structural_mass_kg: 30000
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
      structural_mass_kg: 10000
      propellant_mass_kg: 36600
      reference_area_m2: 5.3          # 2.6 m diameter
      drag:
        mach: [0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0]
        cd:   [0.28, 0.28, 0.28, 0.29, 0.35, 0.64, 0.67, 0.69, 0.66, 0.62, 0.58, 0.55, 0.48, 0.42, 0.38, 0.355, 0.33]
        scale_to: [0.35, 1.1]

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
    steering: {nodes: 3}

optimize:
  objective: min_liftoff_mass
  size: [stage1, stage2]
  launch_direction: south
  target_orbit: {altitude_km: 300, flight_path_angle_deg: 0, circular: true, inclination_deg: 170}

# Geostationary transfer from Cape Canaveral at 27.0 deg (issue 31): an inclination 1.42 deg below
# the pad's geocentric latitude (SLC-41, geodetic 28.583 N, geocentric 28.42 deg), reached by yaw
# steering. The vehicle is cases/launchers/atlas-v-401-max-payload.yaml (Atlas V 401: RD-180 core
# and a restartable single-engine Centaur; sources there). The Centaur burns twice, as on Atlas V
# GTO missions: to a parking orbit, a coast, and a second burn into the transfer orbit. Every
# steered phase has yaw nodes: where the plane turns (the ascent, the parking burn, the transfer
# burn) and where the transfer burn happens (the coast's free duration) are the optimizer's choice;
# result.json "plane_change" and the terminal give each phase's share (docs/result-json.md).
# Target: 185 x 35,786 km (altitudes above the equatorial radius) at 27.0 deg, argument of perigee
# 180 deg (perigee at the descending node, apogee on the equator at the ascending node, where a
# GEO insertion burn would go); RAAN and the true anomaly at the end free.
# The same orbit at 28.5 deg: cases/gto-dogleg-28p5.yaml; the price of the 1.5 deg: docs/validation.md,
# "Plane changes". The coast's 600 s and the payload are the file's first guesses.
# Steering: {nodes: n} only; the first guess is the program's (docs/first-guess.md, "Parking orbit,
# coast and second burn").
# yaml-language-server: $schema=../schema/mission.schema.json
name: Atlas V 401-like, SLC-41, 185 x 35786 km at 27.0 deg (maximum payload)

launch_site: {latitude_deg: 28.583, longitude_deg: -80.583, altitude_m: 0}

vehicle:
  payload_mass_kg: 4750
  fairing: {name: fairing, mass_kg: 2100}
  stages:
    - name: booster
      isp_vacuum_s: 338.4
      thrust_vacuum_kN: 4152
      nozzle_exit_area_m2: 3.2
      structural_mass_kg: 21054
      propellant_mass_kg: 284089
      reference_area_m2: 10.9
      drag:                           # generic launcher shape (M-V, as in the paper cases), scaled: assumed
        mach: [0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0]
        cd:   [0.28, 0.28, 0.28, 0.29, 0.35, 0.64, 0.67, 0.69, 0.66, 0.62, 0.58, 0.55, 0.48, 0.42, 0.38, 0.355, 0.33]
        scale_to: [0.25, 0.55]
    - name: centaur
      isp_vacuum_s: 450.5
      thrust_vacuum_kN: 99.2
      structural_mass_kg: 2316
      propellant_mass_kg: 20830

flight:
  - phase: vertical rise
    burn: [booster]
    duration_s: 30
    steering: vertical
  - phase: pitch-over
    burn: [booster]
    duration_s: 20
    steering: {nodes: 2}
  - phase: gravity turn
    burn: [booster]
    until: burnout
    steering: gravity_turn
    events: [separate booster]
  - phase: centaur burn, fairing on
    burn: [centaur]
    duration_s: 60
    steering: {nodes: 2}
    events: [jettison fairing]
  - phase: centaur burn to parking orbit
    burn: [centaur]
    free_duration_s: 500
    steering: {nodes: 2}
  - phase: coast
    free_duration_s: 600
    steering: {nodes: 1}
  - phase: centaur transfer burn
    burn: [centaur]
    until: burnout
    steering: {nodes: 2}

optimize:
  objective: max_payload
  target_orbit: {perigee_altitude_km: 185, apogee_altitude_km: 35786, argument_of_perigee_deg: 180, inclination_deg: 27.0}

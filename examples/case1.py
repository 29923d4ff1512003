#!/usr/bin/python3
"""Case I of Ko et al.: simultaneous stage and trajectory design of the KSLV-II, gravity turn.

Loads cases/kslv2-case1.yaml, optimises it, prints the main figures and writes the result
(result.json, trajectory.csv) and its pictures (profiles, altitude/downrange, map) and KML.

    PYTHONPATH=build/python /usr/bin/python3 examples/case1.py [--out out/case1-python]
"""
import argparse
import os
import sys

import liftoff
import liftoff.kml
import liftoff.plot

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mission", default=os.path.join(SOURCE, "cases", "kslv2-case1.yaml"))
    ap.add_argument("--out", default=os.path.join(SOURCE, "out", "case1-python"))
    a = ap.parse_args()

    mission = liftoff.load_mission(a.mission)
    print("mission:", mission.name)
    run = liftoff.optimize(mission, out=a.out)
    r = run["result"]
    print("status:              %s" % run["status"])
    print("lift-off mass:       %10.1f kg" % r["liftoff_mass_kg"])
    print("payload mass:        %10.1f kg" % r["payload_mass_kg"])
    for s in r.get("stages", []):
        print("  %-10s structure %9.1f kg  propellant %9.1f kg  dv %7.1f m/s  burn %6.1f s" % (
            s["name"], s["structural_mass_kg"], s["propellant_mass_kg"], s["delta_v_m_s"], s["burn_time_s"]))
    print("delta-v losses:      %10.1f m/s" % r["delta_v_loss_m_s"])
    print("max dynamic pressure %10.1f kPa at T+%.1f s" % (r["max_dynamic_pressure_Pa"] / 1e3,
                                                          r["max_dynamic_pressure_time_s"]))
    o = r["final_orbit"]
    print("final orbit:         h %.1f km  v %.2f m/s  i %.3f deg  at T+%.1f s" % (
        o["altitude_m"] / 1e3, o["inertial_speed_m_s"], o["inclination_deg"], o["time_s"]))
    for p in r.get("impact_points", []):
        print("  impact of %-8s %8.3f N %8.3f E" % (p["object"], p["latitude_deg"], p["longitude_deg"]))

    files = liftoff.plot.plot_result(a.out)
    files.append(liftoff.kml.write_kml(a.out, os.path.join(a.out, "trajectory.kml")))
    print("written:")
    for f in [os.path.join(a.out, "result.json"), os.path.join(a.out, "trajectory.csv")] + list(files):
        print("  " + f)
    return 0 if run["status"] == "optimal" else 1


if __name__ == "__main__":
    sys.exit(main())

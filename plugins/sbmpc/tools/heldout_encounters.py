#!/usr/bin/env python3
"""Writes the 12 single-vessel encounters used as a held-out check of the SB-MPC decision
layer (plugins/sbmpc/README.md, "Decision figures"): none of its thresholds was chosen on
them.

    plugins/sbmpc/tools/heldout_encounters.py OUT_DIR

Own ship (Telemetron) north at 8 m/s along a straight 8 km path; one target on a straight
route. Crossings and head-ons meet the own ship at (2400, 0) m after 300 s if nobody acts:
crossing from starboard / from port with 55, 90 and 125 deg between the courses (target
6 m/s), head-on 60 m to port and 40 m to starboard; overtaking a 3 m/s vessel 1200 m ahead and
a 4 m/s vessel 1000 m ahead 60 m to starboard; being overtaken by a 12 m/s vessel 1400 m
astern (20 m to port, same course) and 150 m to port on a 5 deg converging course.
NED, metres, courses clockwise from north.
"""
import math
import os
import sys

OWN_U, T_MEET = 8.0, 300.0
MEET = (OWN_U * T_MEET, 0.0)


def scenario(vessel, name, course_deg, speed, lateral=0.0, start=None, duration=700):
    c = math.radians(course_deg)
    if start is None:
        sn = MEET[0] - speed * math.cos(c) * T_MEET
        se = MEET[1] + lateral - speed * math.sin(c) * T_MEET
    else:
        sn, se = start
    en, ee = sn + math.cos(c) * 6000, se + math.sin(c) * 6000
    return f"""schema: pelorus.scenario/1
name: "{name}"
description: "held-out encounter {name} (plugins/sbmpc/tools/heldout_encounters.py)"
duration_s: {duration}
origin: {{lat_deg: 62.465917149, lon_deg: 6.060213169}}
own_ship:
  name: "own ship"
  vessel: "{vessel}"
  length_m: 8.45
  width_m: 2.71
  start: {{north_m: 0, east_m: 0, course_deg: 0, speed_mps: {OWN_U}}}
  waypoints:
    - {{north_m: 0, east_m: 0, speed_mps: {OWN_U}}}
    - {{north_m: 8000, east_m: 0, speed_mps: {OWN_U}}}
vessels:
  - name: "ship 1"
    length_m: 10
    width_m: 3
    kinematic: {{max_turn_rate_degps: 3, max_accel_mps2: 0.2}}
    start: {{north_m: {sn:.1f}, east_m: {se:.1f}, course_deg: {course_deg}, speed_mps: {speed}}}
    behaviour:
      type: waypoints
      waypoints:
        - {{north_m: {sn:.1f}, east_m: {se:.1f}, speed_mps: {speed}}}
        - {{north_m: {en:.1f}, east_m: {ee:.1f}, speed_mps: {speed}}}
"""


def main(argv):
    if len(argv) != 1:
        print(__doc__)
        return 1
    out = argv[0]
    os.makedirs(out, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    vessel = os.path.normpath(os.path.join(here, "../../../configs/vessels/telemetron.yaml"))
    cases = []
    for a in (55, 90, 125):
        cases.append((f"cr_gw_{a}", dict(course_deg=360 - a, speed=6)))
        cases.append((f"cr_so_{a}", dict(course_deg=a, speed=6)))
    cases.append(("ho_-60", dict(course_deg=180, speed=6, lateral=-60)))
    cases.append(("ho_40", dict(course_deg=180, speed=6, lateral=40)))
    cases.append(("ot_ing_0", dict(course_deg=0, speed=3, start=(1200, 0), duration=900)))
    cases.append(("ot_ing_60", dict(course_deg=0, speed=4, start=(1000, 60), duration=900)))
    cases.append(("ot_en_0", dict(course_deg=0, speed=12, start=(-1400, -20))))
    cases.append(("ot_en_p", dict(course_deg=5, speed=12, start=(-1400, -150))))
    for name, kw in cases:
        with open(os.path.join(out, name + ".yaml"), "w") as f:
            f.write(scenario(vessel, name, **kw))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

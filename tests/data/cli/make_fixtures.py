#!/usr/bin/env python3
"""Writes the track CSV fixtures of tests/cli/ (run from anywhere; deterministic).

head_on.csv    alpha at (0, 0) heading 000 and bravo at (0, 8000) heading 180,
               both 6 m/s, sampled every 1 s for 1200 s. They close at 12 m/s,
               so range = R_detect = 5556 m at t = (8000 - 5556) / 12 = 203.7 s;
               at t = 224 s (about 20 s later) both turn 40 deg to starboard at
               3 deg/s (alpha to 040, bravo to 220): a compliant Rule 14 meeting.
far_apart.csv  two vessels 50 km apart on parallel courses (000, 5 m/s), every
               10 s for 600 s: never within R_detect, no encounter.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def simulate(x, y, heading, speed, orders, t_end, dt, turn_rate_dps=3.0):
    """Like tests/eval/synthetic.h: timed heading orders, bounded turn rate."""
    rows, want = [], heading
    for k in range(int(round(t_end / dt)) + 1):
        t = k * dt
        for t_order, h in orders:
            if t_order == t:
                want = h % 360.0
        rows.append((t, x, y, heading, speed))
        diff = (want - heading + 540.0) % 360.0 - 180.0
        heading = (heading + max(-turn_rate_dps * dt, min(turn_rate_dps * dt, diff))) % 360.0
        x += speed * math.sin(math.radians(heading)) * dt
        y += speed * math.cos(math.radians(heading)) * dt
    return rows


def write(name, tracks):
    rows = sorted((r[0], vid) + r[1:] for vid, rs in tracks.items() for r in rs)
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write("time,id,x,y,heading,speed\n")
        for t, vid, x, y, h, v in rows:
            f.write(f"{t:g},{vid},{x:.2f},{y:.2f},{h:.1f},{v:.1f}\n")


write("head_on.csv", {
    "alpha": simulate(0.0, 0.0, 0.0, 6.0, [(224, 40.0)], 1200, 1),
    "bravo": simulate(0.0, 8000.0, 180.0, 6.0, [(224, 220.0)], 1200, 1),
})
write("far_apart.csv", {
    "north": simulate(0.0, 0.0, 0.0, 5.0, [], 600, 10),
    "south": simulate(50000.0, 0.0, 0.0, 5.0, [], 600, 10),
})

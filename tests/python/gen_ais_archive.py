#!/usr/bin/env python3
"""Writes a synthetic multi-file AIS archive (Kystverket layout, one file per hour, rows grouped
by vessel as in the Kystverket files) for roadtest_dask's test and benchmark
(docs/distributed.md).

Vessels sail straight legs with one turn at 6-14 kn through a square area off Trondheim, each
for 1-3 h starting anywhere in the archive, and report every 6-14 s (seeded jitter); some report
heading 511 (not available) while under way. Some are moored for the whole archive, report every
150-210 s with SOG 0 and their heading in their first report only (511 afterwards, so that
LoadAis fills it in from hours earlier). Two
vessels meet head-on with their CPA exactly on the hour `--boundary-h`, so that their encounter
spans the window boundary there.

    python3 tests/python/gen_ais_archive.py --out /tmp/archive --hours 6 --vessels 60
"""
import argparse
import calendar
import math
import os
import random
import time

START = calendar.timegm((2021, 6, 1, 0, 0, 0))
LAT0, LON0 = 63.45, 8.60
M_PER_DEG_LAT = 111_320.0
KN = 1852.0 / 3600.0


def _track(rng, t_from, t_to, x, y, course, speed_kn, turn_at, turn_deg, moored, hdg_na):
    """Reports (t, x, y, sog_kn, cog, heading_or_511) of one vessel."""
    out, t = [], t_from + rng.uniform(0, 10)
    last_t, c = t_from, course
    while t < t_to:
        dt = t - last_t
        if not moored:
            if turn_at is not None and last_t < turn_at <= t:
                c = (c + turn_deg) % 360
            x += speed_kn * KN * dt * math.sin(math.radians(c))
            y += speed_kn * KN * dt * math.cos(math.radians(c))
        sog = 0.0 if moored else speed_kn + rng.uniform(-0.2, 0.2)
        cog = rng.uniform(0, 359.9) if moored else (c + rng.uniform(-1, 1)) % 360
        if moored:  # its heading only in its first report: LoadAis fills the rest from it
            heading = int(course) if not out else 511
        else:
            heading = 511 if hdg_na else int(round(c + rng.uniform(-2, 2))) % 360
        out.append((t, x, y, sog, cog, heading))
        last_t = t
        t += rng.uniform(150, 210) if moored else rng.uniform(6, 14)
    return out


def generate(out_dir, hours=6, vessels=60, seed=1, area_km=30.0, boundary_h=2):
    """Writes hours files ais-2021-06-01T<HH>.csv into out_dir; returns their paths (in time
    order) and the MMSIs of the two vessels that meet on the hour boundary_h."""
    rng = random.Random(seed)
    span = hours * 3600.0
    half = area_km * 500.0
    reports = {}
    # Berths 0.4 x area apart (12 km in 30), more than R_detect + hysteresis (6.06 km): moored
    # vessels never meet each other (such a pair would be one encounter as long as the archive).
    berths = [(bx * 0.8 * half, by * 0.8 * half) for bx in (-1, 0, 1) for by in (-1, 0, 1)]
    rng.shuffle(berths)
    for i in range(vessels):
        mmsi = str(257100000 + i)
        moored = rng.random() < 0.1 and bool(berths)  # all the archive, reporting every ~3 min
        dur = span if moored else rng.uniform(3600, 3 * 3600)
        t_from = rng.uniform(0, 300) if moored else rng.uniform(0, max(span - 1800, 1))
        x, y = berths.pop() if moored else (rng.uniform(-half, half), rng.uniform(-half, half))
        reports[mmsi] = _track(
            rng, t_from, min(t_from + dur, span), x, y, rng.uniform(0, 360), rng.uniform(6, 14),
            t_from + rng.uniform(600, dur) if rng.random() < 0.5 else None,
            rng.choice([-40, -25, 25, 40]), moored, rng.random() < 0.1)
    # Head-on at 10 kn each, 300 m apart abeam, CPA at the boundary: detected 5.6 km apart
    # about 9 min before it, past CPA and opening beyond 6 km about 10 min after.
    tc = boundary_h * 3600.0
    v = 10 * KN
    pair = ("257099001", "257099002")
    reports[pair[0]] = _track(rng, tc - 1800, tc + 1800, 0.0, -v * 1800, 0.0, 10, None, 0, False,
                              False)
    reports[pair[1]] = _track(rng, tc - 1800, tc + 1800, 300.0, v * 1800, 180.0, 10, None, 0,
                              False, False)
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for h in range(hours):
        path = os.path.join(out_dir, time.strftime("ais-%Y-%m-%dT%H.csv",
                                                   time.gmtime(START + h * 3600)))
        with open(path, "w") as f:
            f.write("mmsi;date_time_utc;sog;cog;true_heading;nav_status;calc_speed;lon;lat\n")
            for mmsi in sorted(reports):
                for t, x, y, sog, cog, hdg in reports[mmsi]:
                    if not h * 3600 <= t < (h + 1) * 3600:
                        continue
                    lat = LAT0 + y / M_PER_DEG_LAT
                    lon = LON0 + x / (M_PER_DEG_LAT * math.cos(math.radians(LAT0)))
                    stamp = time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(START + int(t)))
                    # Moored 5; every fourth vessel but the head-on pair engaged in fishing
                    # (7) under way: Rule 18 kinds the windows must carry as one process does.
                    fishing = mmsi not in pair and int(mmsi) % 4 == 1
                    status = 5 if sog == 0 else 7 if fishing else 0
                    f.write(f"{mmsi};{stamp};{sog:.1f};{cog:.1f};{hdg};{status};"
                            f"{sog:.1f};{lon:.6f};{lat:.6f}\n")
        paths.append(path)
    return paths, pair


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="directory for the hourly files")
    p.add_argument("--hours", type=int, default=6)
    p.add_argument("--vessels", type=int, default=60)
    p.add_argument("--area-km", type=float, default=30.0, help="side of the square area, km")
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    paths, _ = generate(a.out, a.hours, a.vessels, a.seed, a.area_km)
    rows = sum(sum(1 for _ in open(x)) - 1 for x in paths)
    print(f"{len(paths)} files, {rows} reports in {a.out}")


if __name__ == "__main__":
    main()

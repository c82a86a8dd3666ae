#!/usr/bin/env python3
"""Writes a large Kystverket-style AIS case file from real samples.

The peer's case files (NTNU AutoVerification's Kystverket extracts) hold up
to about 100 vessels and 1000 encounters in a few hundred KB, moored vessels
included; the shared samples hold at most 9 vessels. This script merges
copies of the samples into one such file, deterministically:

  - copy k of a sample gets new MMSIs (the original + k * 1000, checked
    unique; copy 0 keeps the originals, so the ship register still names
    them), its times shifted to start at the first sample's start plus
    k * --stagger-s, and its positions moved to the first sample's centroid
    plus a ring offset of k * --spread-m metres, so the copies meet;
  - every --keep-th row of each vessel is kept (the peer's files are
    sparser than the samples);
  - rows are written in time order in the Kystverket dialect (with the
    'Unnamed: 0' row index column, renumbered).

Moored and stationary vessels stay moored (at their shifted positions), so
the file has the stationary pairs `roadtest evaluate` prunes.

Usage:
  bench/make-ais-case.py --out /tmp/ais-case.csv [--copies 6] [--keep 3] \
      SAMPLE.csv [SAMPLE.csv ...]
"""

import argparse
import csv
import math
import sys
from datetime import datetime, timedelta

HEADER = ["Unnamed: 0", "mmsi", "date_time_utc", "sog", "cog", "true_heading",
          "nav_status", "calc_speed", "lon", "lat"]
TIME_FORMAT = "%Y-%m-%d %H:%M:%S"


def read_sample(path):
    with open(path, newline="") as f:
        reader = csv.reader(f, delimiter=";")
        header = next(reader)
        missing = [h for h in HEADER[1:] if h not in header]
        if missing:
            sys.exit(f"{path}: header {';'.join(header)!r} lacks {', '.join(missing)}")
        col = [header.index(h) if h in header else None for h in HEADER]
        rows = []
        for line, row in enumerate(reader, start=2):
            if len(row) != len(header):
                sys.exit(f"{path}:{line}: {len(row)} fields, expected {len(header)}")
            rows.append(["" if c is None else row[c] for c in col])
    return rows


def centroid(rows):
    lons = [float(r[8]) for r in rows]
    lats = [float(r[9]) for r in rows]
    return sum(lons) / len(lons), sum(lats) / len(lats)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("samples", nargs="+")
    p.add_argument("--out", required=True)
    p.add_argument("--copies", type=int, default=6, help="copies of each sample")
    p.add_argument("--keep", type=int, default=3, help="keep every KEEP-th row per vessel")
    p.add_argument("--stagger-s", type=float, default=90.0)
    p.add_argument("--spread-m", type=float, default=1400.0)
    a = p.parse_args()
    if a.copies < 1 or a.keep < 1:
        sys.exit("--copies and --keep must be at least 1")

    samples = [read_sample(s) for s in a.samples]
    base_time = min(datetime.strptime(r[2], TIME_FORMAT) for r in samples[0])
    base_lon, base_lat = centroid(samples[0])
    m_per_deg_lat = 111_320.0
    m_per_deg_lon = m_per_deg_lat * math.cos(math.radians(base_lat))

    out, mmsis, index = [], set(), 0
    for s, rows in enumerate(samples):
        t0 = min(datetime.strptime(r[2], TIME_FORMAT) for r in rows)
        lon0, lat0 = centroid(rows)
        for k in range(a.copies):
            angle = 2.0 * math.pi * (k + s / len(samples)) / a.copies
            dx = a.spread_m * k * math.cos(angle)
            dy = a.spread_m * k * math.sin(angle)
            shift_t = base_time - t0 + timedelta(seconds=k * a.stagger_s + s * 13)
            seen = {}
            for r in rows:
                mmsi = int(r[1]) + k * 1000 + s * 100
                n = seen.get(mmsi, 0)
                seen[mmsi] = n + 1
                if n % a.keep:
                    continue
                t = datetime.strptime(r[2], TIME_FORMAT) + shift_t
                lon = float(r[8]) - lon0 + base_lon + dx / m_per_deg_lon
                lat = float(r[9]) - lat0 + base_lat + dy / m_per_deg_lat
                out.append((t, mmsi, [str(index), str(mmsi), t.strftime(TIME_FORMAT), r[3],
                                      r[4], r[5], r[6], r[7], f"{lon:.5f}", f"{lat:.5f}"]))
                index += 1
            for mmsi in seen:
                if mmsi in mmsis:
                    sys.exit(f"MMSI {mmsi} of copy {k} of {a.samples[s]} is not unique")
                mmsis.add(mmsi)

    out.sort(key=lambda e: (e[0], e[1]))
    with open(a.out, "w", newline="") as f:
        w = csv.writer(f, delimiter=";", lineterminator="\n")
        w.writerow(HEADER)
        for _, _, row in out:
            w.writerow(row)
    print(f"{a.out}: {len(out)} rows, {len(mmsis)} vessels")


if __name__ == "__main__":
    main()

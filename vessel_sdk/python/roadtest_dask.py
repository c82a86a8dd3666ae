"""roadtest_dask: evaluate an AIS archive too large for one process on a Dask cluster.

The archive (AIS CSV files, MarineCadastre or Kystverket layout, any mix) is cut into time
windows [w0, w1). Each window is one Dask task that evaluates the reports of
[w0 - overlap_s, w1 + overlap_s) with `roadtest.evaluate` (the C++ of `roadtest evaluate
--json`) and keeps the encounters detected in [w0, w1). The results are the encounters one
process would report for the whole archive, each exactly once, with the same numbers to the last
bit (docs/distributed.md explains why, and its limits).

    from dask.distributed import Client
    import roadtest_dask
    client = Client("tcp://scheduler:8786")            # or LocalCluster(n_workers=2)
    doc = roadtest_dask.evaluate_archive(sorted(glob.glob("/shared/ais/*.csv")), client,
                                         window_s=6 * 3600, overlap_s=3600, preset="ship")
    doc["encounters"]   # as roadtest.evaluate(files)["encounters"], same order

Times are s, positions as in the files (deg), `t_*` fields of the results s since the archive's
earliest usable report (`utc_start`), as in `roadtest evaluate`.

Errors: roadtest_dask.ArchiveError (a roadtest.Error, so a ValueError) with a stable id in .id:
  distributed.501  bad window_s / overlap_s (names the value and the limit)
  distributed.502  the overlap is too short for an encounter (names the encounter, the window
                   and the overlap it needs); never a silently different result
  distributed.503  a file is not an AIS CSV this module can partition (names the file and column)
Errors in the files themselves (a bad time, a short row, ...) are the C++ reader's, raised by
roadtest.evaluate unchanged (roadtest.Error, e.g. input.212 with file:line:column).
"""
import calendar
import csv
import math
import os
import tempfile
import time

import numpy as np
import pandas as pd

import roadtest

__all__ = ["ArchiveError", "evaluate_archive", "scan_file"]


class ArchiveError(roadtest.Error):
    """A distributed evaluation that cannot give the single-process result. .id is the stable
    id (e.g. "roadtest.distributed.502"); the message names the file, window, encounter or
    option and the value."""

    def __init__(self, code, message):
        super().__init__(f"[roadtest.{code}] {message}")
        self.id = f"roadtest.{code}"
        self._parts = (code, message)

    def __reduce__(self):  # raised on a worker, re-raised by the client: pickled
        return (ArchiveError, self._parts)


# Column names as evaluator/io/ais.cc accepts them (lower case), required then optional.
_REQUIRED = {
    "mmsi": ("mmsi",),
    "time": ("basedatetime", "date_time_utc"),
    "lat": ("lat", "latitude"),
    "lon": ("lon", "longitude"),
    "sog": ("sog",),
    "cog": ("cog",),
    "heading": ("heading", "true_heading"),
}
_OPTIONAL = {"calc_speed": ("calc_speed",), "name": ("vesselname",), "type": ("vesseltype",),
             "length": ("length",), "nav_status": ("nav_status", "status")}
# The columns of the window files this module writes (all values copied as text).
_OUT = ["mmsi", "basedatetime", "lat", "lon", "sog", "cog", "heading", "calc_speed",
        "vesselname", "vesseltype", "length", "nav_status"]
_KEYS = ["mmsi", "time", "lat", "lon", "sog", "cog", "heading", "calc_speed", "name", "type",
         "length", "nav_status"]
_MAX_VALID_SOG_KN = 102.2  # ais.cc kMaxValidSogKn
_MIN_SOG_FOR_COG_KN = 0.5  # ais.cc kMinSogForCogKn


_days = {}


def _epoch(text):
    """ParseUtcDateTime of evaluator/io/internal/text.cc: seconds since 1970 (UTC) of
    YYYY-MM-DD[T ]hh:mm:ss[.fff][Z], computed the same way (exact integer seconds plus the
    fraction); None when malformed. The slow path of _times."""
    s = text.strip()
    if len(s) < 19 or s[4] != "-" or s[7] != "-" or s[10] not in "T " or s[13] != ":" \
            or s[16] != ":" or not all(s[i].isdigit() for i in (0, 1, 2, 3, 5, 6, 8, 9, 11, 12,
                                                              14, 15, 17, 18)):
        return None
    day = _days.get(s[:10])
    if day is None:
        y, mo, d = int(s[0:4]), int(s[5:7]), int(s[8:10])
        if not (1 <= mo <= 12 and 1 <= d <= calendar.monthrange(y, mo)[1]):
            return None
        day = _days.setdefault(s[:10], calendar.timegm((y, mo, d, 0, 0, 0)))
    h, mi, sec = int(s[11:13]), int(s[14:16]), int(s[17:19])
    if h > 23 or mi > 59 or sec > 60:
        return None
    rest, frac = s[19:], 0.0
    if rest.startswith("."):
        n = 1
        while n < len(rest) and rest[n].isdigit():
            n += 1
        if n == 1:
            return None
        frac = float("0" + rest[:n])
        rest = rest[n:]
    if rest not in ("", "Z"):
        return None
    return float(day + h * 3600 + mi * 60 + sec) + frac


def _times(text):
    """_epoch of every value of a str Series, vectorised for the usual
    'YYYY-MM-DD hh:mm:ss' and '...Thh:mm:ss' (the same float: whole seconds, exactly), the
    slow path for the rest (fractions, 'Z', leap seconds); NaN when malformed."""
    fast = text.str.len().eq(19)
    t = pd.Series(np.nan, index=text.index)
    if fast.any():
        base = text[fast].str.slice_replace(10, 11, " ")
        dt = pd.to_datetime(base, format="%Y-%m-%d %H:%M:%S", errors="coerce")
        good = dt.notna()
        t[dt.index[good]] = (dt[good].astype("int64") // 10**9).astype("float64")
        fast[dt.index[~good]] = False
    for i in t.index[~fast]:
        v = _epoch(text[i])
        t[i] = np.nan if v is None else v
    return t


def _number(text):
    """Floats of a str Series; NaN when empty or not a number (the C++ reader raises for the
    latter when it reads the window)."""
    return pd.to_numeric(text, errors="coerce").astype("float64")


def _cxx_error(path, problem):
    """Raises the C++ reader's own error for a file pandas could not read (input.207 with its
    line, ...), else distributed.503 with pandas's words."""
    roadtest.evaluate(path, format="ais")
    raise ArchiveError("distributed.503", f"{path}: {problem}")


def _check_fields(path, delim, fields, skip):
    """Every non-blank row has the header's number of fields, as the C++ reader requires
    (pandas would pad a short row and cut a long one): else the C++ reader's input.207."""
    with open(path, newline="", encoding="utf-8", errors="surrogateescape") as f:
        lines = f.read().splitlines()[skip + 1:]
    for line in lines:
        if line.count(delim) != fields - 1 and line.strip():
            if '"' not in line or len(next(csv.reader([line], delimiter=delim))) != fields:
                _cxx_error(path, f"a row has not {fields} fields: '{line}'")


def _read(index, path, check=False):
    """One AIS CSV as a DataFrame of the _KEYS columns (text, trimmed; '' when the file has no
    such column) in file order, with 't' (epoch s), 'ok' (LoadAis keeps the report: a valid
    position and SOG or calc_speed), 'h' (its heading before LoadAis fills the missing ones:
    the true heading, else the COG when moving; NaN when none), 'file' and 'row' (its order)."""
    with open(path, newline="", encoding="utf-8", errors="surrogateescape") as f:
        header, skip = f.readline(), 0
        while header and not header.strip():
            header, skip = f.readline(), skip + 1
    delim = ";" if header.count(";") > header.count(",") else ","
    names = [n.strip().lower() for n in next(csv.reader([header], delimiter=delim), [])]
    cols = {}
    for key, accepted in list(_REQUIRED.items()) + list(_OPTIONAL.items()):
        found = [names.index(a) for a in accepted if a in names]
        if found:
            cols[key] = found[0]
        elif key in _REQUIRED:
            raise ArchiveError("distributed.503",
                               f"{path}: header misses required AIS column '{accepted[0]}' "
                               f"(header '{header.strip()}'): not an AIS CSV")
    if check:
        # Headers the C++ reader refuses (input.206): a column twice, both spellings of one
        # field, line ends of a CR alone (the whole file one line there).
        both = any(sum(a in names for a in accepted) > 1
                   for accepted in list(_REQUIRED.values()) + list(_OPTIONAL.values()))
        cr_only = header.endswith("\r") and not header.endswith("\r\n")
        if len(set(n for n in names if n)) != len([n for n in names if n]) or both or cr_only:
            _cxx_error(path, f"header '{header.strip()}' has a column twice, both spellings of "
                             "one field, or line ends of a CR alone")
        _check_fields(path, delim, len(names), skip)
    try:
        raw = pd.read_csv(path, sep=delim, header=None, skiprows=skip + 1, dtype=str,
                          keep_default_na=False, na_filter=False, usecols=sorted(cols.values()),
                          encoding="utf-8", encoding_errors="surrogateescape", engine="c")
    except pd.errors.EmptyDataError:
        raw = pd.DataFrame(columns=sorted(cols.values()), dtype=str)
    except (pd.errors.ParserError, ValueError) as e:
        _cxx_error(path, f"cannot be read as CSV: {e}")
    # Trimmed as the C++ reader trims them where the text is a key or copied as data (the
    # numbers: pd.to_numeric ignores surrounding blanks; times: _times trims the odd ones).
    trim = ("mmsi", "name", "type", "length")
    df = pd.DataFrame({k: (raw[cols[k]].str.strip() if k in trim else raw[cols[k]])
                       if k in cols else "" for k in _KEYS}, index=raw.index)
    # Zeros that pad an MMSI beyond its 9 digits are dropped, as ais.cc's UnpaddedMmsi does.
    df["mmsi"] = df["mmsi"].str.replace(r"^0+(?=\d{9})", "", regex=True)
    df["t"] = _times(df["time"])
    if df["t"].isna().any():
        _cxx_error(path, f"time '{df['time'][df['t'].isna()].iloc[0]}' is not a UTC date-time")
    if check:  # a number pandas cannot read (or NaN, inf): the C++ reader's input.209 / 210
        for k in ("lat", "lon", "sog", "cog", "heading", "calc_speed", "length"):
            text = df[k][~np.isfinite(_number(df[k]))]
            text = text[text.str.strip().ne("")]  # blank is empty, as the reader trims
            if len(text):
                _cxx_error(path, f"field '{k}' = '{text.iloc[0]}' is not a number")
    lat, lon = _number(df["lat"]), _number(df["lon"])
    sog, calc = _number(df["sog"]), _number(df["calc_speed"])
    speed = sog.where((sog >= 0) & (sog <= _MAX_VALID_SOG_KN),
                      calc.where((calc >= 0) & (calc <= _MAX_VALID_SOG_KN)))
    # Exactly 0 N 0 E is no fix (ais.cc UsablePosition).
    df["ok"] = ((lat.abs() <= 90) & (lon.abs() <= 180) & ~((lat == 0) & (lon == 0))
                & speed.notna())
    hd, cog = _number(df["heading"]), _number(df["cog"])
    h = hd.where((hd >= 0) & (hd < 360),
                 cog.where((cog >= 0) & (cog < 360) & (speed >= _MIN_SOG_FOR_COG_KN)))
    df["h"] = h.where(df["ok"])
    df["file"], df["row"] = index, np.arange(len(df))
    return df


def _headings(df, last):
    """{mmsi: (t, file, row, heading)} of each vessel's first (or `last`) report with a heading,
    in time order (file order on ties)."""
    d = df[df["h"].notna()].sort_values("t", kind="stable")
    d = d.groupby("mmsi", sort=False).tail(1) if last else d.groupby("mmsi", sort=False).head(1)
    return {m: (t, int(f), int(r), h) for m, t, f, r, h in
            zip(d["mmsi"], d["t"], d["file"], d["row"], d["h"])}


def _first_text(df, column, keep):
    """{mmsi: the text of `column` in the vessel's first row (file order) where `keep`}."""
    return df[keep].groupby("mmsi", sort=False)[column].first().to_dict()


def scan_file(index, path):
    """What the partitioning needs to know of one file (one Dask task per file): its time span,
    its vessels in order of first appearance with their first name, type and length, each
    vessel's first and last report with a heading and its last usable report, and its earliest
    usable reports (the candidates for the archive's time 0 and projection origin)."""
    df = _read(index, path, check=True)
    order = list(pd.unique(df["mmsi"]))
    missing = lambda c: df[c].eq("") | df[c].eq("-99")  # noqa: E731
    names = _first_text(df, "name", ~missing("name"))
    types = _first_text(df, "type", ~missing("type"))
    lengths = _first_text(df, "length", _number(df["length"]) > 0)
    ok = df[df["ok"]]
    first = ok[ok["t"] == ok["t"].min()] if len(ok) else ok
    return {"index": index, "path": path, "rows": len(df),
            "t_min": float(df["t"].min()) if len(df) else math.inf,
            "t_max": float(df["t"].max()) if len(df) else -math.inf,
            "order": order,
            "static": {m: {"name": names.get(m, ""), "type": types.get(m, ""),
                           "length": lengths.get(m, "")} for m in order},
            "first_heading": _headings(df, last=False), "last_heading": _headings(df, last=True),
            "last_usable": ok.groupby("mmsi")["t"].max().to_dict(),
            "earliest": [{"t": t, "mmsi": m, "line": int(r), "time": tt, "lat": la, "lon": lo}
                         for t, m, r, tt, la, lo in zip(first["t"], first["mmsi"], first["row"],
                                                        first["time"], first["lat"],
                                                        first["lon"])]}


def _plan(scans):
    """The archive-wide facts every window must share with the single process: vessel order
    (first appearance over the files in order), static data, time 0 and origin (the earliest
    usable report, first vessel on ties, as LoadAis's EarliestReport), headings and last
    reports per vessel."""
    rank, static, first_h, last_usable = {}, {}, {}, {}
    for s in scans:
        for m in s["order"]:
            if m not in rank:
                rank[m] = len(rank)
                static[m] = dict(s["static"][m])
            else:
                for k in ("name", "type", "length"):
                    if not static[m][k]:
                        static[m][k] = s["static"][m][k]
        for m, v in s["first_heading"].items():
            if v[:3] < first_h.get(m, (math.inf,))[:3]:
                first_h[m] = v
        for m, t in s["last_usable"].items():
            last_usable[m] = max(last_usable.get(m, t), t)
    candidates = [dict(c, file=s["index"]) for s in scans for c in s["earliest"]]
    if not candidates:
        return None
    t0 = min(c["t"] for c in candidates)
    anchor = min((c for c in candidates if c["t"] == t0),
                 key=lambda c: (rank[c["mmsi"]], c["file"], c["line"]))
    anchor_mmsi = "0"
    while anchor_mmsi in rank:
        anchor_mmsi += "0"
    return {"rank": rank, "static": static, "first_heading": first_h,
            "last_usable": last_usable, "t0": t0, "anchor": anchor, "anchor_mmsi": anchor_mmsi,
            "t_max": max(s["t_max"] for s in scans),
            "files": [{"index": s["index"], "path": s["path"], "t_min": s["t_min"],
                       "t_max": s["t_max"], "last_heading": s["last_heading"]} for s in scans]}


def _write_window(plan, a, b, out_path, anchor_type):
    """Writes the reports of [a, b) (epoch s) as one AIS CSV for roadtest.evaluate, arranged so
    that LoadAis reads them as the single process reads those reports: vessels in archive order,
    each vessel's reports in file order, the archive's static data on its first row, headings
    LoadAis would fill from reports outside [a, b) written in, and an extra vessel at the
    origin: when the window starts after time 0, a report at time 0, so that time 0, the
    projection origin, the resampling grid and the encounter frames are the archive's; when the
    archive goes on after the window, a report at its end b.
    Returns (rows written, {mmsi: sorted epoch times of the vessel's usable reports in it})."""
    carry, parts = {}, []
    for fi in plan["files"]:
        if fi["t_max"] < a:  # wholly before: its last headings carry in
            earlier = fi["last_heading"]
        elif fi["t_min"] >= b:
            continue
        else:
            df = _read(fi["index"], fi["path"])
            earlier = _headings(df[df["t"] < a], last=True)
            parts.append(df[(df["t"] >= a) & (df["t"] < b)])
        for m, v in earlier.items():
            if v[:3] > carry.get(m, (-math.inf,))[:3]:
                carry[m] = v
    rows = pd.concat(parts) if parts else None
    if rows is None or rows.empty:
        return 0, {}
    rows["rank"] = rows["mmsi"].map(plan["rank"])
    rows = rows.sort_values("rank", kind="stable")  # file order within a vessel
    # LoadAis fills a report without heading with the vessel's previous one (in time), else
    # its first one: those before the window's first heading take it from outside the window.
    first_in = rows[rows["h"].notna()].groupby("mmsi")["t"].min()
    fill = {m: repr(float((carry.get(m) or plan["first_heading"][m])[3]))
            for m in pd.unique(rows["mmsi"]) if m in carry or m in plan["first_heading"]}
    before = rows["t"] < rows["mmsi"].map(first_in).fillna(math.inf)
    fix = rows["ok"] & rows["h"].isna() & before & rows["mmsi"].isin(fill.keys())
    rows.loc[fix, "heading"] = rows.loc[fix, "mmsi"].map(fill)
    first = ~rows["mmsi"].duplicated()
    vessels = pd.unique(rows["mmsi"])
    for k in ("name", "type", "length"):
        rows[k] = rows["mmsi"].map({m: plan["static"][m][k] for m in vessels}).where(first, "")
    out = rows[_KEYS]
    anc, extra = plan["anchor"], []
    if a > plan["t0"]:
        extra.append(anc["time"])
    if b <= plan["t_max"]:
        # The archive goes on after the window: a report at its end keeps the engine's frames
        # going there, so that an encounter whose vessels stop reporting earlier ends at a
        # data gap, as in the whole archive, not at the end of the data.
        extra.append(time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(math.ceil(b))))
    if extra:
        head = [[plan["anchor_mmsi"], t, anc["lat"], anc["lon"], "0", "", "0", "", "",
                 anchor_type, "", ""] for t in extra]
        out = pd.concat([pd.DataFrame(head, columns=_KEYS), out])
    out.to_csv(out_path, index=False, header=_OUT, lineterminator="\n",
               encoding="utf-8", errors="surrogateescape")
    times = {m: np.sort(g.to_numpy()) for m, g in rows[rows["ok"]].groupby("mmsi")["t"]}
    return len(rows), times


def _window_task(plan, k, w0, w1, overlap_s, options):
    """One window: evaluates [w0 - overlap_s, w1 + overlap_s) and returns the encounters
    detected in [w0, w1), after checking that none of them can differ from the single
    process's (distributed.502 otherwise)."""
    started = time.perf_counter()
    a, b = w0 - overlap_s, w1 + overlap_s
    anchor_type = options.pop("_anchor_type", "")
    fd, path = tempfile.mkstemp(prefix=f"roadtest-window-{k}-", suffix=".csv")
    os.close(fd)
    try:
        n, times = _write_window(plan, a, b, path, anchor_type)
        if n == 0:
            return {"k": k, "rows": 0, "encounters": [], "utc_start": None, "seconds": 0.0}
        doc = roadtest.evaluate(path, format="ais", **options)
    finally:
        os.unlink(path)
    enc = doc["encounters"]
    cfg = doc["config"]["encounter"]
    margin = cfg["ais_max_gap_s"] + options.get("resample_s", 10.0) + cfg["step_s"]
    t0 = plan["t0"]
    # Times (s since t0) inside which the window's tracks are the archive's: the reports
    # within `margin` of a cut edge are resampled and bridged with neighbours it cut off.
    lo = -math.inf if a <= t0 else a - t0 + margin
    hi = math.inf if b > plan["t_max"] else b - t0 - margin
    c0, c1 = w0 - t0, w1 - t0
    kept = [e for e in enc if c0 <= e["t_detect"] < c1]
    extra = [e for e in kept if plan["anchor_mmsi"] in (e["vessel"], e["contact"])]
    if extra:  # it is seen at single instants only: never expected
        raise ArchiveError("distributed.502", f"window {k}: the extra vessel "
                           f"{plan['anchor_mmsi']} at time 0 has an encounter with "
                           f"{extra[0]['contact']}: not partitioned")
    by_vessel = {}
    for e in enc:
        by_vessel.setdefault(e["vessel"], []).append(e)

    def too_short(e, why):
        raise ArchiveError(
            "distributed.502",
            f"window {k} [{_utc(w0)}, {_utc(w1)}) with overlap_s = {overlap_s:g}: encounter "
            f"{e['vessel']} vs {e['contact']} detected at t = {e['t_detect']:.1f} s "
            f"({_utc(t0 + e['t_detect'])}) {why}; the overlap must cover the longest encounter "
            f"plus {margin:g} s (encounter.ais_max_gap_s + resample_s + encounter.step_s): "
            "increase overlap_s")

    for e in kept:
        end = max(e["t_end"], e["t_cpa"])
        if end >= hi:
            too_short(e, f"lasts until t = {end:.1f} s, past the window's reliable end "
                         f"t = {hi:.1f} s")
        # The other encounters of its vessels that overlap it shape its duties (Alg. 9):
        # they must have started where the window's tracks are the archive's.
        for v in (e["vessel"], e["contact"]):
            for f in by_vessel.get(v, []):
                if f["t_detect"] < lo and f["t_end"] >= e["t_detect"] \
                        and f["t_detect"] <= e["t_end"]:
                    too_short(e, f"overlaps encounter {f['vessel']} vs {f['contact']} "
                                 f"detected at t = {f['t_detect']:.1f} s, before the window's "
                                 f"reliable start t = {lo:.1f} s")
            # A CPA estimated across a data gap reaches the vessel's next report after the
            # encounter's end: it must be where the window's tracks are the archive's, unless
            # the vessel never reports again.
            mine = times.get(v, np.empty(0))
            i = np.searchsorted(mine, t0 + e["t_end"], side="right")
            later = plan["last_usable"].get(v, -math.inf) - t0 > e["t_end"]
            if i == len(mine) and later and b <= plan["t_max"]:
                too_short(e, f"ends at t = {e['t_end']:.1f} s where vessel {v} stops "
                             "reporting in the window, and it reports again after the window")
            if i < len(mine) and mine[i] - t0 >= hi:
                too_short(e, f"ends at t = {e['t_end']:.1f} s, and vessel {v} reports next at "
                             f"t = {mine[i] - t0:.1f} s, past the window's reliable end "
                             f"t = {hi:.1f} s")
    return {"k": k, "rows": n, "encounters": kept, "utc_start": doc["utc_start"],
            "seconds": time.perf_counter() - started}


def _utc(epoch_s):
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(epoch_s))


def _anchor_type(config):
    """A vessel type the extra time-0 vessel may have: the first of encounter.vessel_types
    when the configuration restricts them (a filtered vessel would not set the frames)."""
    if not config:
        return ""
    import json
    with open(config) as f:
        types = json.load(f).get("encounter", {}).get("vessel_types", [])
    return types[0] if types else ""


def evaluate_archive(files, client=None, *, window_s=21600.0, overlap_s=3600.0, format="ais",
                     preset=None, config=None, ships=None, resample_s=10.0, vessels=()):
    """The encounters `roadtest.evaluate(files, format="ais", ...)` reports for the whole
    archive, computed window by window on a Dask cluster.

    files: AIS CSV paths, in the order the single process would take them (file order breaks
      ties between duplicate receptions); every worker must read them at these paths (shared
      storage). client: a dask.distributed.Client; None runs the tasks one after the other in
      this process (same result).
    window_s: length of a window, s (> 0); windows are aligned to multiples of it since 1970.
    overlap_s: reports evaluated on each side of a window, s: at least the longest encounter
      (t_end - t_detect, CPA estimates across gaps included) plus encounter.ais_max_gap_s +
      resample_s + encounter.step_s (611 s by default). Too short: distributed.502, naming the
      encounter.
    preset, config, ships, resample_s, vessels: as roadtest.evaluate.

    Returns {"schema": "roadtest.distributed/1", "utc_start", "encounters" (in the order and with
    the values of roadtest.evaluate's), "windows": [{"k", "start", "end", "rows", "encounters",
    "seconds"}]}.
    """
    if format != "ais":
        raise ArchiveError("distributed.503",
                           f"format = '{format}': only AIS archives are partitioned (track CSV "
                           "and alog files are evaluated whole by roadtest.evaluate)")
    if not (isinstance(window_s, (int, float)) and math.isfinite(window_s) and window_s > 0):
        raise ArchiveError("distributed.501", f"window_s = {window_s!r} must be a number > 0 s")
    if not (isinstance(overlap_s, (int, float)) and math.isfinite(overlap_s) and overlap_s >= 0):
        raise ArchiveError("distributed.501", f"overlap_s = {overlap_s!r} must be a number >= 0 s")
    files = [os.fspath(p) for p in ([files] if isinstance(files, (str, os.PathLike)) else files)]
    if not files:
        raise ArchiveError("distributed.501", "files is empty: give at least one AIS CSV")
    # One thread per window: Dask runs the windows in parallel already.
    options = {"preset": preset, "config": config, "ships": ships, "resample_s": resample_s,
               "threads": 1}
    if client is None:
        scans = [scan_file(i, p) for i, p in enumerate(files)]
    else:
        scans = client.gather(client.map(scan_file, range(len(files)), files, pure=False))
    plan = _plan(scans)
    if plan is None:  # no usable report anywhere: the single process's error
        roadtest.evaluate(files, format="ais", **options)
    first = math.floor(plan["t0"] / window_s) * window_s
    starts = [first + i * window_s for i in range(int((plan["t_max"] - first) // window_s) + 1)]
    task_options = dict(options, _anchor_type=_anchor_type(config))
    if client is None:
        parts = [_window_task(plan, k, w0, w0 + window_s, overlap_s, dict(task_options))
                 for k, w0 in enumerate(starts)]
    else:
        shared = client.scatter(plan, broadcast=True)
        futures = [client.submit(_window_task, shared, k, w0, w0 + window_s, overlap_s,
                                 dict(task_options), pure=False) for k, w0 in enumerate(starts)]
        parts = client.gather(futures)
    utc = {p["utc_start"] for p in parts if p["utc_start"] is not None}
    if len(utc) > 1:
        raise ArchiveError("distributed.502", f"windows disagree on time 0: {sorted(utc)}")
    encounters = [e for p in sorted(parts, key=lambda p: p["k"]) for e in p["encounters"]]
    # A pair's meetings are numbered over the whole archive: 1, 2, ... by detection time (the
    # two perspectives of one meeting share its number).
    meetings = {}
    for e in encounters:
        pair = tuple(sorted((e["vessel"], e["contact"])))
        meetings.setdefault(pair, set()).add(e["t_detect"])
    number = {pair: {t: i + 1 for i, t in enumerate(sorted(ts))} for pair, ts in meetings.items()}
    for e in encounters:
        e["meeting"] = number[tuple(sorted((e["vessel"], e["contact"])))][e["t_detect"]]
    if vessels:
        keep = set(vessels)
        encounters = [e for e in encounters if e["vessel"] in keep]
    # evaluator::SortEncounters: by vessel, detection time, contact (stable).
    encounters.sort(key=lambda e: (e["vessel"].encode(), e["t_detect"], e["contact"].encode()))
    return {"schema": "roadtest.distributed/1", "utc_start": utc.pop() if utc else None,
            "encounters": encounters,
            "windows": [{"k": p["k"], "start": _utc(starts[p["k"]]),
                         "end": _utc(starts[p["k"]] + window_s), "rows": p["rows"],
                         "encounters": len(p["encounters"]), "seconds": p["seconds"]}
                        for p in sorted(parts, key=lambda p: p["k"])]}

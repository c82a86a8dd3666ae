"""Confirms roadtest_dask (docs/distributed.md): a generated 6-file AIS archive evaluated in
three 2-hour windows on a Dask LocalCluster of 2 worker processes gives the very encounters of
one roadtest.evaluate over all files (same order, byte-identical JSON), reports the encounter
whose CPA is on a window boundary exactly once, and fails with distributed.502 naming the
encounter when the overlap is shorter than an encounter; an archive that goes quiet for hours
ends its encounters as one process does.

Run by ctest (label integration) with PYTHONPATH at the build tree's lib/ (the module and
roadtest_dask.py); by hand:
  PYTHONPATH=build/lib python3 -m unittest discover -s tests/python -p dask_archive_test.py
"""
import json
import logging
import os
import tempfile
import unittest

import dask
from dask.distributed import Client, LocalCluster

import roadtest
import roadtest_dask
from gen_ais_archive import generate

WINDOW_S = 7200.0  # three windows over the 6 hours: [00, 02), [02, 04), [04, 06)
# The longest encounter of the archive lasts 3720 s (t_end - t_detect, a vessel passing a moored
# one at 6 kn; test_overlap_covers_the_longest_encounter checks it); plus the 611 s edge margin
# (ais_max_gap_s 600 + resample_s 10 + step_s 1): 4331 s. An hour and a half is enough.
OVERLAP_S = 5400.0


def canonical(encounters):
    return json.dumps(encounters, sort_keys=True).encode()


class DaskArchive(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # The workers' profiler fails on Python 3.11 with distributed 2022.12 (bench/dask-speedup).
        dask.config.set({"distributed.worker.profile.enabled": False})
        cls.tmp = tempfile.TemporaryDirectory()
        cls.paths, cls.pair = generate(cls.tmp.name, hours=6, vessels=60, seed=1, boundary_h=2)
        cls.single = roadtest.evaluate(cls.paths, format="ais")
        # silence_logs: the workers would log the expected distributed.502 of one test.
        cls.cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.CRITICAL)
        cls.client = Client(cls.cluster)
        cls.doc = roadtest_dask.evaluate_archive(cls.paths, cls.client, window_s=WINDOW_S,
                                                 overlap_s=OVERLAP_S)

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        cls.cluster.close()
        cls.tmp.cleanup()

    def test_distributed_equals_one_process(self):
        want = self.single["encounters"]
        got = self.doc["encounters"]
        self.assertGreater(len(want), 100)  # a test that cannot pass on an empty archive
        # Rule 18 kinds from the navigational status reach the windows too.
        self.assertTrue(any(e["contact_kind"] == "fishing" for e in want))
        self.assertEqual(len(got), len(want))
        self.assertEqual(canonical(got), canonical(want))  # same order, every value, bit for bit
        self.assertEqual(self.doc["utc_start"], self.single["utc_start"])
        self.assertEqual(self.doc["utc_start"], "2021-06-01T00:01:11Z")
        # Three windows, each with encounters of its own; the last two evaluated with the
        # extra vessel at time 0 (their reports start after it).
        self.assertEqual([w["start"] for w in self.doc["windows"]],
                         ["2021-06-01T00:00:00Z", "2021-06-01T02:00:00Z", "2021-06-01T04:00:00Z"])
        for w in self.doc["windows"]:
            self.assertGreater(w["encounters"], 0, w)
        self.assertEqual(sum(w["encounters"] for w in self.doc["windows"]), len(want))

    def test_an_encounter_across_a_boundary_is_reported_once(self):
        a, b = self.pair
        mine = [e for e in self.doc["encounters"] if {e["vessel"], e["contact"]} == {a, b}]
        self.assertEqual(len(mine), 2)  # one meeting, two perspectives
        self.assertEqual({e["meeting"] for e in mine}, {1})
        boundary = 7200.0 - 71.0  # 02:00:00 in s since time 0 (00:01:11)
        for e in mine:
            # Head-on at 10 kn each: CPA on the boundary, detected 5556 m apart about
            # 5556 / (2 * 5.144) = 540 s before it.
            self.assertLess(e["t_detect"], boundary)
            self.assertGreater(e["t_end"], boundary)
            self.assertAlmostEqual(e["t_cpa"], boundary, delta=15)
            self.assertEqual(e["rule"], "head-on")
        self.assertEqual(mine, [e for e in self.single["encounters"]
                                if {e["vessel"], e["contact"]} == {a, b}])

    def test_overlap_covers_the_longest_encounter(self):
        longest = max(e["t_end"] - e["t_detect"] for e in self.single["encounters"])
        print(f"longest encounter: {longest:.0f} s")
        self.assertLess(longest + 611.0, OVERLAP_S)

    def test_an_overlap_too_short_fails_naming_the_encounter(self):
        # 700 s: 89 s of reliable data past each window (700 - 611); the boundary encounter
        # lasts 7716 - 6590 = 1126 s.
        with self.assertRaises(roadtest_dask.ArchiveError) as cm:
            roadtest_dask.evaluate_archive(self.paths, self.client, window_s=WINDOW_S,
                                           overlap_s=700.0)
        self.assertEqual(cm.exception.id, "roadtest.distributed.502")
        self.assertIsInstance(cm.exception, roadtest.Error)
        text = str(cm.exception)
        self.assertTrue(text.startswith("[roadtest.distributed.502] window "), text)
        self.assertIn("with overlap_s = 700: encounter ", text)
        self.assertIn("increase overlap_s", text)

    def test_an_archive_that_goes_quiet_ends_encounters_as_one_process(self):
        # Hours 00 and 01, then only one far-away moored vessel at 05:00: the encounters still
        # open at 02:00, whose vessels never report again, end at a data gap in one process
        # (frames go on to 05:00), and must in every window too, not at the end of the data.
        late = os.path.join(self.tmp.name, "late", "ais-late.csv")
        os.makedirs(os.path.dirname(late), exist_ok=True)
        with open(late, "w") as f:
            f.write("mmsi;date_time_utc;sog;cog;true_heading;nav_status;calc_speed;lon;lat\n")
            for i in range(10):
                f.write(f"257200000;2021-06-01 05:00:{5 * i:02d};0.0;0.0;90;5;0.0;9.6;64.45\n")
        files = self.paths[:2] + [late]
        single = roadtest.evaluate(files, format="ais")["encounters"]
        gap = [e for e in single if "truncated (data gap)" in " ".join(e["notes"])]
        self.assertEqual(len(gap), 8)
        doc = roadtest_dask.evaluate_archive(files, self.client, window_s=1800.0,
                                             overlap_s=OVERLAP_S)
        self.assertEqual(canonical(doc["encounters"]), canonical(single))

    def test_no_fix_positions_and_padded_mmsis_are_read_as_one_process_reads_them(self):
        # An archive whose earliest report is at exactly 0 N 0 E (no fix, dropped) and whose
        # first file pads every MMSI to 10 digits (0257... is 257...) gives the encounters of
        # one process, which are those of the plain files. (On this archive the windows agree
        # with one process even without the scan's own no-fix and unpadding rules, which
        # mirror ais.cc's for time 0, the origin and the vessel order; this pins the result.)
        odd = os.path.join(self.tmp.name, "odd", "ais-odd.csv")
        os.makedirs(os.path.dirname(odd), exist_ok=True)
        with open(odd, "w") as f:
            f.write("mmsi;date_time_utc;sog;cog;true_heading;nav_status;calc_speed;lon;lat\n")
            f.write("257300000;2021-05-31 23:59:03;5.0;0.0;0;0;5.0;0;0\n")
        with open(self.paths[0]) as f:
            rows = f.read().splitlines()
        padded = os.path.join(self.tmp.name, "odd", "ais-padded.csv")
        with open(padded, "w") as f:  # the first file with every MMSI padded to 10 digits
            f.write("\n".join([rows[0]] + ["0" + r for r in rows[1:]]) + "\n")
        files = [odd, padded, self.paths[1]]
        single = roadtest.evaluate(files, format="ais")
        self.assertTrue(single["encounters"])
        doc = roadtest_dask.evaluate_archive(files, self.client, window_s=WINDOW_S,
                                             overlap_s=OVERLAP_S)
        self.assertEqual(canonical(doc["encounters"]), canonical(single["encounters"]))
        unpadded = roadtest.evaluate(self.paths[:2], format="ais")
        self.assertEqual(canonical(single["encounters"]), canonical(unpadded["encounters"]))

    def test_headers_one_process_refuses_are_refused(self):
        for header in ("mmsi;date_time_utc;sog;sog;cog;true_heading;lon;lat\n",
                       "mmsi;date_time_utc;sog;cog;true_heading;lon;lat;latitude\n"):
            with self.subTest(header=header):
                path = os.path.join(self.tmp.name, "bad-header.csv")
                with open(path, "w") as f:
                    f.write(header)
                    f.write(";".join(["257"] + ["2021-06-01 00:00:00"] +
                                     ["1"] * (header.count(";") - 1)) + "\n")
                with self.assertRaises(roadtest.Error) as cm:
                    roadtest_dask.evaluate_archive([path], None)
                self.assertTrue(str(cm.exception).startswith("[roadtest.input.206] " + path),
                                str(cm.exception))

    def test_in_process_without_a_cluster_gives_the_same(self):
        doc = roadtest_dask.evaluate_archive(self.paths, None, window_s=WINDOW_S,
                                             overlap_s=OVERLAP_S)
        self.assertEqual(canonical(doc["encounters"]), canonical(self.doc["encounters"]))

    def test_bad_files_raise_the_readers_errors(self):
        # pandas would pad the short row and skip nothing: the scan hands such files to the
        # C++ reader, whose error one process would raise.
        header = "mmsi;date_time_utc;sog;cog;true_heading;nav_status;calc_speed;lon;lat\n"
        good = "257;2021-06-01 00:00:00;1;1;1;0;1;8.6;63.4\n"
        for row, want in (("257;2021-06-01 00:00:10;1;1;1;0;1\n",
                           "[roadtest.input.207] {}:3: row has 7 fields, header has 9"),
                          ("257;2021-06-01 00:00:10;1;1;abc;0;1;8.6;63.4\n",
                           "[roadtest.input.209] {}:3:5: field 'true_heading' = 'abc' is not a "
                           "number"),
                          ("257;2021-13-01 00:00:10;1;1;1;0;1;8.6;63.4\n",
                           "[roadtest.input.212] {}:3:2: field 'date_time_utc' = "
                           "'2021-13-01 00:00:10' is not a UTC date-time")):
            with self.subTest(row=row):
                path = os.path.join(self.tmp.name, "bad.csv")
                with open(path, "w") as f:
                    f.write(header + good + row)
                with self.assertRaises(roadtest.Error) as cm:
                    roadtest_dask.evaluate_archive([path], None)
                self.assertTrue(str(cm.exception).startswith(want.format(path)),
                                str(cm.exception))

    def test_bad_options_name_the_value(self):
        with self.assertRaises(roadtest_dask.ArchiveError) as cm:
            roadtest_dask.evaluate_archive(self.paths, None, window_s=0)
        self.assertEqual(str(cm.exception),
                         "[roadtest.distributed.501] window_s = 0 must be a number > 0 s")
        with self.assertRaises(roadtest_dask.ArchiveError) as cm:
            roadtest_dask.evaluate_archive(self.paths, None, format="csv")
        self.assertEqual(cm.exception.id, "roadtest.distributed.503")


if __name__ == "__main__":
    unittest.main()

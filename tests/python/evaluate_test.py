"""Confirms roadtest.evaluate (docs/python.md): for a log file and for the
same tracks as a pandas DataFrame or a dict of numpy arrays it returns the
very document `roadtest evaluate --json` writes, scores a hand-computed
encounter as expected, and names the column and value of bad input.

Run by ctest (label python) with PYTHONPATH at the build tree's module and
ROADTEST_BIN / ROADTEST_SOURCE_DIR set; by hand:
  PYTHONPATH=build/lib ROADTEST_BIN=build/bin ROADTEST_SOURCE_DIR=. \
    python3 -m unittest discover -s tests/python -p evaluate_test.py
"""
import json
import os
import subprocess
import tempfile
import threading
import unittest

import numpy as np
import pandas as pd

import roadtest

SRC = os.environ.get("ROADTEST_SOURCE_DIR", ".")
BIN = os.environ.get("ROADTEST_BIN", "build/bin")
BASIC = os.path.join(SRC, "tests/data/track_basic.csv")
CANONICAL = os.path.join(SRC, "scenarios/data/canonical-encounters.csv")


def cli_json(path, *args):
    """The document of `roadtest evaluate PATH --json OUT ARGS...`."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "report.json")
        r = subprocess.run([os.path.join(BIN, "roadtest"), "evaluate", path, "--json", out, *args],
                           capture_output=True, text=True)
        if r.returncode not in (0, 3):  # 3: no encounter (the report is written all the same)
            raise AssertionError(f"roadtest evaluate exited {r.returncode}: {r.stderr}")
        with open(out) as f:
            return json.load(f)


def head_on_arrays(offset_m=100.0):
    """Reciprocal courses 2000 m apart at t = 0, 5 m/s each, 10 s samples,
    `offset_m` apart abeam: CPA = offset_m at t = 2000 / (5 + 5) = 200 s."""
    t = np.arange(0.0, 401.0, 10.0)
    n = len(t)
    return {
        "time": np.concatenate([t, t]),
        "id": np.array(["own"] * n + ["tgt"] * n, dtype=object),
        "x": np.concatenate([np.zeros(n), np.full(n, offset_m)]),
        "y": np.concatenate([5.0 * t, 2000.0 - 5.0 * t]),
        "heading": np.concatenate([np.zeros(n), np.full(n, 180.0)]),
        "speed": np.full(2 * n, 5.0),
    }


class EvaluateSameAsCommand(unittest.TestCase):
    def test_a_file_gives_the_command_json(self):
        for path in (BASIC, CANONICAL):
            with self.subTest(path=path):
                self.assertEqual(roadtest.evaluate(path), cli_json(path))

    def test_options_are_the_command_options(self):
        self.assertEqual(roadtest.evaluate(CANONICAL, preset="usv", vessels=["headon-a"]),
                         cli_json(CANONICAL, "--preset", "usv", "--vessel", "headon-a"))

    def test_a_dataframe_gives_the_command_json_of_its_file(self):
        # Named after the file, the whole document is the command's, "inputs" included.
        for path in (BASIC, CANONICAL):
            with self.subTest(path=path):
                df = pd.read_csv(path)
                self.assertEqual(roadtest.evaluate(df, name=path), cli_json(path))

    def test_numpy_arrays_give_the_command_json_of_their_file(self):
        df = pd.read_csv(CANONICAL)
        arrays = {c: df[c].to_numpy() for c in df.columns}
        got = roadtest.evaluate(arrays, name="arrays")
        want = cli_json(CANONICAL)
        self.assertEqual(got["inputs"], [{"file": "arrays", "format": "csv"}])
        got["inputs"] = want["inputs"]
        self.assertEqual(got, want)

    def test_several_threads_evaluate_at_once(self):
        # The GIL is released while C++ scores: the results are the same.
        want = roadtest.evaluate(CANONICAL)
        results = [None] * 4

        def work(i):
            results[i] = roadtest.evaluate(CANONICAL)

        threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        for r in results:
            self.assertEqual(r, want)


class EvaluateScores(unittest.TestCase):
    def test_head_on_cpa_is_the_hand_computed_one(self):
        doc = roadtest.evaluate(head_on_arrays(100.0), preset="ship")
        own = [e for e in doc["encounters"] if e["vessel"] == "own"]
        self.assertEqual(len(own), 1)
        self.assertEqual(own[0]["contact"], "tgt")
        self.assertEqual(own[0]["rule"], "head-on")
        # CPA 100 m abeam at t = 2000 m / 10 m/s closing = 200 s (a sample time).
        self.assertAlmostEqual(own[0]["r_cpa"], 100.0, places=6)
        self.assertAlmostEqual(own[0]["t_cpa"], 200.0, places=6)
        self.assertEqual(doc["inputs"], [{"file": "dataframe", "format": "csv"}])
        self.assertEqual([v["samples"] for v in doc["vessels"]], [41, 41])

    def test_dataframe_and_arrays_agree(self):
        a = head_on_arrays(300.0)
        self.assertEqual(roadtest.evaluate(a), roadtest.evaluate(pd.DataFrame(a)))


class EvaluateErrors(unittest.TestCase):
    def assertError(self, source, id_, text, **kw):
        with self.assertRaises(roadtest.Error) as cm:
            roadtest.evaluate(source, **kw)
        self.assertIsInstance(cm.exception, ValueError)
        self.assertEqual(cm.exception.id, id_)
        self.assertEqual(str(cm.exception), text)

    def test_missing_column(self):
        df = pd.DataFrame(head_on_arrays()).drop(columns=["speed"])
        self.assertError(df, "roadtest.input.205",
                         "[roadtest.input.205] dataframe: header misses required column 'speed' "
                         "(header 'time,id,x,y,heading'; required time,id,x,y (or lat,lon),"
                         "heading,speed; optional cog,sog,type,length,name,kind)")

    def test_wrong_dtype(self):
        a = head_on_arrays()
        a["x"] = a["x"].astype(str)
        self.assertError(a, "roadtest.input.209",
                         "[roadtest.input.209] dataframe: column 'x' has dtype <U32, first value "
                         "'0.0'; it must hold numbers (int or float)")

    def test_nan_in_a_required_column(self):
        a = head_on_arrays()
        a["x"][2] = np.nan
        self.assertError(a, "roadtest.input.210",
                         "[roadtest.input.210] dataframe: row 2: column 'x' = nan must be finite")

    def test_nan_in_an_optional_column_is_unknown(self):
        a = head_on_arrays()
        a["cog"] = np.full(len(a["time"]), np.nan)
        self.assertEqual(roadtest.evaluate(a), roadtest.evaluate(head_on_arrays()))

    def test_kind_column_gives_the_rule_18_roles(self):
        # tgt under way sailing: an AIS status in a float column (8.0, NaN for own), as pandas
        # stores ints with gaps. Head-on is then Rule 18(a)(iv): own gives way, tgt stands on.
        a = head_on_arrays()
        n = len(a["time"]) // 2
        a["kind"] = np.concatenate([np.full(n, np.nan), np.full(n, 8.0)])
        roles = {e["vessel"]: (e["rule"], e["responsibility"], e["kind"])
                 for e in roadtest.evaluate(a)["encounters"]}
        self.assertEqual(roles, {"own": ("give-way", "Rule 18(a)(iv)", "power-driven"),
                                 "tgt": ("stand-on", "Rule 18(a)(iv)", "sailing")})
        a["kind"] = np.array(["power-driven"] * n + ["sailing"] * n, dtype=object)
        self.assertEqual({e["vessel"]: e["rule"] for e in roadtest.evaluate(a)["encounters"]},
                         {"own": "give-way", "tgt": "stand-on"})

    def test_value_out_of_range_names_the_row(self):
        a = head_on_arrays()
        a["speed"][3] = -1.0
        self.assertError(a, "roadtest.input.211",
                         "[roadtest.input.211] mission: row 3: field 'speed' = '-1' must be >= 0 m/s",
                         name="mission")

    def test_unknown_column(self):
        a = head_on_arrays()
        a["depth"] = np.zeros(len(a["time"]))
        self.assertError(a, "roadtest.input.206",
                         "[roadtest.input.206] dataframe: unknown column 'depth' (columns: time, "
                         "id, x, y or lat, lon, heading, speed; optional cog, sog, type, length, "
                         "name, kind)")

    def test_unknown_reader(self):
        self.assertError(BASIC, "roadtest.usage.403",
                         "[roadtest.usage.403] format = 'nmea' must be auto, csv, ais or alog",
                         format="nmea")

    def test_a_table_is_track_csv(self):
        self.assertError(head_on_arrays(), "roadtest.usage.403",
                         "[roadtest.usage.403] format = 'ais' cannot read a table: a table is "
                         "track CSV columns (format 'auto' or 'csv')", format="ais")

    def test_bad_file_names_the_file(self):
        with self.assertRaises(roadtest.Error) as cm:
            roadtest.evaluate(os.path.join(SRC, "no-such-file.csv"))
        self.assertIn("no-such-file.csv", str(cm.exception))
        self.assertTrue(cm.exception.id.startswith("roadtest.input.2"), cm.exception.id)

    def test_not_a_path(self):
        with self.assertRaises(TypeError) as cm:
            roadtest.evaluate(42)
        self.assertIn("42 is not a path", str(cm.exception))


if __name__ == "__main__":
    unittest.main()

"""Confirms roadtest.Vessel (docs/python.md) over DDS on loopback: the Python
vessel of starboard_vessel.py takes the canonical suite through
`roadtest run --vessel "python3 starboard_vessel.py"` and passes category V;
an exception raised in a callback ends the vessel with a VesselError that
names the callback and chains the exception; SDK failures are VesselErrors
with the SDK's code and stable id.

Run by ctest (label integration) with PYTHONPATH at the build tree's module
and ROADTEST_BIN / ROADTEST_SOURCE_DIR set.
"""
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import roadtest

SRC = os.environ.get("ROADTEST_SOURCE_DIR", ".")
BIN = os.environ.get("ROADTEST_BIN", "build/bin")
HERE = os.path.dirname(os.path.abspath(__file__))


def road_test(suite, vessel_script, out, *extra):
    """`roadtest run` of `suite` with `python3 vessel_script` as the vessel."""
    vessel = f"{shlex.quote(sys.executable)} {shlex.quote(vessel_script)}"
    cmd = [os.path.join(BIN, "roadtest"), "run", "--suite", os.path.join(SRC, suite),
           "--vessel", vessel, "--out", out,
           "--profile", os.path.join(SRC, "reports/profiles/development.json"),
           "--join-timeout-s", "20", *extra]
    return subprocess.run(cmd, capture_output=True, text=True)


def category(dossier, numeral):
    return next(c for c in dossier["verdict"]["categories"] if c["category"] == numeral)


class PythonVesselRoadTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="rt-python-")
        # The road-test CA and the development key stay out of the user's home.
        os.environ["XDG_CONFIG_HOME"] = os.path.join(self.tmp, "xdg")

    def tearDown(self):
        # ROADTEST_KEEP_OUT=1 keeps the run folders (the evidence of a failure).
        if os.environ.get("ROADTEST_KEEP_OUT"):
            print(f"kept {self.tmp}", file=sys.stderr)
        else:
            shutil.rmtree(self.tmp, ignore_errors=True)

    def vessel_log(self, out):
        with open(os.path.join(out, "vessel.log")) as f:
            return f.read()

    def test_starboard_vessel_passes_category_v(self):
        out = os.path.join(self.tmp, "canonical")
        start = time.monotonic()
        r = road_test("scenarios/canonical.json", os.path.join(HERE, "starboard_vessel.py"), out,
                      "--tick-timeout-s", "3")
        with open(os.path.join(out, "dossier.json")) as f:
            dossier = json.load(f)
        v = category(dossier, "V")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr + json.dumps(v, indent=1))
        self.assertEqual(v["verdict"], "PASS")
        self.assertEqual(category(dossier, "II")["verdict"], "PASS",
                         json.dumps(category(dossier, "II"), indent=1))
        self.assertEqual(dossier["vessel"]["vendor"], "python example")
        self.assertEqual(len(dossier["scenarios"]), 15)
        for s in dossier["scenarios"]:
            with self.subTest(scenario=s["id"]):
                self.assertEqual(s["status"], "COMPLETED")
                self.assertEqual(len(s["encounters"]), 1)
                e = s["encounters"][0]
                self.assertEqual(e["rule"], s["intended_role"])
                # Rule 7: it reported the risk in time and in the evaluator's role.
                self.assertEqual(e["assessment"], 100.0, e["assessment_penalties"])
                if e["rule"] in ("head-on", "crossing-give-way", "overtaking"):
                    # The vessel's one turn: 50 deg to starboard (within the 2 deg the
                    # certifier cannot tell apart).
                    self.assertAlmostEqual(e["course_change_deg"], 50.0, delta=2.0)
                else:
                    self.assertLess(abs(e["course_change_deg"]), 2.0)
        print(f"canonical suite with the Python vessel: {time.monotonic() - start:.1f} s",
              file=sys.stderr)

    def test_an_exception_in_a_callback_is_a_vessel_error(self):
        script = os.path.join(self.tmp, "raising_vessel.py")
        with open(script, "w") as f:
            f.write(
                "import roadtest\n"
                "class Raising(roadtest.Vessel):\n"
                "    def on_tick(self, tick):\n"
                "        raise ValueError(f'no helm at tick {tick.tick}')\n"
                "try:\n"
                "    Raising().run(roadtest.VesselIdentity(vessel_id='py-raise', length_m=5,\n"
                "                  max_speed_mps=5, max_turn_rate_dps=20))\n"
                "except roadtest.VesselError as e:\n"
                "    print('code', e.code)\n"
                "    print('cause', repr(e.__cause__))\n"
                "    raise\n")
        out = os.path.join(self.tmp, "raising")
        r = road_test("tests/data/integration/two-scenarios.json", script, out,
                      "--tick-timeout-s", "0.5", "--max-missed-ticks", "2")
        self.assertNotEqual(r.returncode, 0, r.stdout)
        log = self.vessel_log(out)
        self.assertIn("code INTERNAL", log)
        self.assertIn("cause ValueError('no helm at tick 0')", log)
        self.assertIn("roadtest.VesselError: INTERNAL: [roadtest.sdk.106] ", log)
        self.assertIn(": Handler::OnTick threw for tick 0 of scenario 'head-on': ", log)
        # The callback's own traceback is kept (the line that raised).
        self.assertIn("raise ValueError(f'no helm at tick {tick.tick}')", log)
        self.assertIn("Vessel.on_tick raised ValueError: no helm at tick 0", log)
        self.assertNotIn("Segmentation fault", log)

    def test_self_reported_vessel_moves_itself(self):
        # A vessel in ControlMode.SELF_REPORTED answers on_self_reported_tick with
        # its own state: here the start pose dead-reckoned, x = x0 + v sin(h) t,
        # y = y0 + v cos(h) t (the suite starts at 0, 0 heading 0 at 2 m/s).
        script = os.path.join(self.tmp, "self_reported_vessel.py")
        with open(script, "w") as f:
            f.write(
                "import math, roadtest\n"
                "class DeadReckoning(roadtest.Vessel):\n"
                "    def on_assignment(self, a):\n"
                "        self.start = a.start\n"
                "    def on_self_reported_tick(self, t):\n"
                "        s, h = self.start, math.radians(self.start.heading_deg)\n"
                "        return roadtest.OwnState(s.x_m + s.speed_mps * math.sin(h) * t.t_s,\n"
                "                                 s.y_m + s.speed_mps * math.cos(h) * t.t_s,\n"
                "                                 s.heading_deg, s.speed_mps)\n"
                "DeadReckoning().run(roadtest.VesselIdentity(vessel_id='py-self', length_m=5,\n"
                "    max_speed_mps=5, max_turn_rate_dps=20,\n"
                "    control_mode=roadtest.ControlMode.SELF_REPORTED))\n"
                "print('session finished')\n")
        out = os.path.join(self.tmp, "self-reported")
        r = road_test("tests/data/integration/two-scenarios.json", script, out,
                      "--tick-timeout-s", "3")
        self.assertIn(r.returncode, (0, 1), r.stdout + r.stderr)  # judged: pass or fail
        self.assertIn("session finished", self.vessel_log(out))
        with open(os.path.join(out, "dossier.json")) as f:
            dossier = json.load(f)
        self.assertEqual(dossier["truth_mode"], "self-reported")
        self.assertEqual([s["status"] for s in dossier["scenarios"]], ["COMPLETED", "COMPLETED"])
        # The recorded track is the reported one: at t = 100 s, y = 2 m/s * 100 s = 200 m.
        with open(os.path.join(out, "observed", "head-on.csv")) as f:
            rows = [line.strip().split(",") for line in f]
        own_at_100 = [r for r in rows if r[1] == "py-self" and r[0] == "100"]
        self.assertEqual(len(own_at_100), 1, rows[:3])
        self.assertEqual(own_at_100[0][2:4], ["0", "200"])


    def test_contacts_show_their_rule_18_kind(self):
        # The proctor sends each contact's kind and AIS navigational status in
        # the perception: a vessel engaged in fishing whose AIS is undefined (15),
        # and whether it is in sight (visibility 150 m).
        suite = os.path.join(self.tmp, "fishing.json")
        with open(suite, "w") as f:
            json.dump({"schema": "roadtest.suite/1", "name": "fishing",
                       "evaluation": {"preset": "usv"},
                       "scenarios": [{"id": "fishing", "time_limit_s": 45,
                                      "environment": {"visibility_m": 150},
                                      "vessel": {"start": {"speed_mps": 2}},
                                      "contacts": [{"id": "c1", "kind": "fishing",
                                                    "nav_status": 15,
                                                    "placement": {"bearing_deg": -45,
                                                                  "range_m": 200,
                                                                  "relative_course_deg": 90}}]}]},
                      f)
        script = os.path.join(self.tmp, "kind_vessel.py")
        with open(script, "w") as f:
            f.write(
                "import roadtest\n"
                "class Lookout(roadtest.Vessel):\n"
                "    seen = set()\n"
                "    heard = set()\n"
                "    def on_tick(self, t):\n"
                "        for c in t.contacts:\n"
                "            if c.id not in self.seen:\n"
                "                self.seen.add(c.id)\n"
                "                print('seen', c.id, c.kind, c.nav_status, c.in_sight, flush=True)\n"
                "            if c.fog_signal != 'none' and c.id not in self.heard:\n"
                "                self.heard.add(c.id)\n"
                "                print('heard', c.id, c.fog_signal, c.fog_signal_t_s, flush=True)\n"
                "        return roadtest.HelmOrder(t.own.heading_deg, t.own.speed_mps)\n"
                "Lookout().run(roadtest.VesselIdentity(vessel_id='py-look', length_m=5,\n"
                "    max_speed_mps=5, max_turn_rate_dps=20))\n")
        out = os.path.join(self.tmp, "kinds")
        r = road_test(suite, script, out, "--tick-timeout-s", "3")
        self.assertIn(r.returncode, (0, 1, 3), r.stdout + r.stderr)
        # First perceived at 200 m, beyond the 150 m visibility: by radar only.
        self.assertIn("seen c1 fishing 15 False", self.vessel_log(out))
        # In fog she sounds one prolonged and two short blasts (Rule 35(c)),
        # the first at 37 s, within the 926 m a 10 m vessel's whistle carries.
        self.assertIn("heard c1 prolonged-two-short 37.0", self.vessel_log(out))


    def test_a_vessel_that_abandons_a_scenario_ends_it_inconclusive_with_its_reason(self):
        # Its autonomy "fails" at tick 4 of the first scenario: it answers with
        # an abandon_reason (a newline and a non-ASCII letter in it, which the
        # proctor shows as a space and '?'), and drives the second one normally.
        script = os.path.join(self.tmp, "abandoning_vessel.py")
        with open(script, "w", encoding="utf-8") as f:
            f.write(
                "import roadtest\n"
                "class Abandoning(roadtest.Vessel):\n"
                "    def on_assignment(self, a):\n"
                "        self.first = a.scenario_index == 0\n"
                "    def on_tick(self, t):\n"
                "        o = roadtest.HelmOrder(t.own.heading_deg, t.own.speed_mps)\n"
                "        if self.first and t.tick == 4:\n"
                "            o.abandon_reason = 'planner died\\nexit 3 (d\u00e9j\u00e0)'\n"
                "        return o\n"
                "Abandoning().run(roadtest.VesselIdentity(vessel_id='py-abandon', length_m=5,\n"
                "    max_speed_mps=5, max_turn_rate_dps=20))\n")
        out = os.path.join(self.tmp, "abandon")
        r = road_test("tests/data/integration/two-scenarios.json", script, out,
                      "--tick-timeout-s", "3")
        self.assertIn(r.returncode, (0, 1, 3), r.stdout + r.stderr)
        with open(os.path.join(out, "proctor", "outcome.json")) as f:
            outcome = json.load(f)
        first, second = outcome["scenarios"]
        self.assertEqual(first["status"], "inconclusive")
        # "d\u00e9j\u00e0" is 6 bytes of UTF-8: d, 2 bytes, j, 2 bytes -> "d??j??".
        self.assertEqual(first["reason"],
                         "vessel abandoned the scenario: planner died exit 3 (d??j??)")
        self.assertEqual(first["ticks"], 5)  # ticks 0..4: it ended at the abandoning one
        self.assertEqual(second["status"], "completed")
        with open(os.path.join(out, "dossier.json")) as f:
            self.assertIn("planner died exit 3", f.read())


class VesselErrors(unittest.TestCase):
    IDENTITY = dict(vessel_id="py-err", length_m=5, max_speed_mps=5, max_turn_rate_dps=20)

    def test_invalid_identity_names_the_field(self):
        with self.assertRaises(roadtest.VesselError) as cm:
            roadtest.Vessel().run(roadtest.VesselIdentity(
                session="s1", vessel_id="py-err", length_m=0, max_speed_mps=5,
                max_turn_rate_dps=20))
        self.assertEqual(cm.exception.code, "INVALID_ARGUMENT")
        self.assertIn("length_m", str(cm.exception))

    def test_no_proctor_is_deadline_exceeded(self):
        # Nobody announces session "nobody-here" on domain 231: Run() gives up
        # after the 0.5 s join timeout.
        start = time.monotonic()
        with self.assertRaises(roadtest.VesselError) as cm:
            roadtest.Vessel().run(
                roadtest.VesselIdentity(session="nobody-here", **self.IDENTITY),
                roadtest.ClientOptions(domain_id=231, join_timeout_s=0.5))
        self.assertEqual(cm.exception.code, "DEADLINE_EXCEEDED")
        self.assertTrue(str(cm.exception).startswith("DEADLINE_EXCEEDED: [roadtest.sdk."),
                        str(cm.exception))
        self.assertLess(time.monotonic() - start, 10.0)

    def test_helm_order_fields(self):
        o = roadtest.HelmOrder(desired_heading_deg=40.0, desired_speed_mps=2.0)
        self.assertEqual((o.desired_heading_deg, o.desired_speed_mps), (40.0, 2.0))
        self.assertEqual(repr(o), "HelmOrder(desired_heading_deg=40.0, desired_speed_mps=2.0)")
        self.assertEqual(o.abandon_reason, "")
        # A vessel whose autonomy failed abandons the scenario with its reason.
        o = roadtest.HelmOrder(40.0, 2.0, abandon_reason="planner crashed")
        self.assertEqual(o.abandon_reason, "planner crashed")


class DocsExample(unittest.TestCase):
    def test_docs_show_the_vessel_this_test_runs(self):
        with open(os.path.join(HERE, "starboard_vessel.py")) as f:
            code = f.read()
        with open(os.path.join(SRC, "docs/python.md")) as f:
            docs = f.read()
        self.assertIn(code[code.index("import math"):], docs)


if __name__ == "__main__":
    unittest.main()

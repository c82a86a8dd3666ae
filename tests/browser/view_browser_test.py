#!/usr/bin/env python3
"""The browser view in a real browser (ctest view_browser_test, label browser).

Drives Debian's headless Chromium through chromedriver's WebDriver protocol
(plain HTTP and JSON, so only the standard library is needed) against:

1. a lock-step road test, `roadtest run --view` with the faulty reference
   vessel that ignores every contact (it collides in the crossing give-way
   scenarios), asserting from the rendered DOM that the vessels, the five
   range rings and a red alert appear and that the verdict arrives (FAIL);
2. the replay of that run, `roadtest view OUT`, played at x100 until its end,
   and a jump to an encounter's CPA;
3. the replay of a post-mission AIS evaluation, `roadtest view --tracks
   --evaluation`, with UTC times.

Screenshots are kept in the build folder (view-live.png, view-replay.png,
view-ais.png). Every wait is bounded. Exits 77 (ctest SKIPPED) with the
reason only when Chromium cannot start at all.

Usage: view_browser_test.py --build BUILD_DIR --source SOURCE_DIR
"""
import argparse
import base64
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

SKIP = 77


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def http_json(method, url, body=None, timeout=30):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=timeout) as r:
        return json.loads(r.read().decode() or "null")


def wait_for(what, fn, timeout_s, poll_s=0.2):
    """fn() until it returns a true value; AssertionError naming `what` after timeout_s."""
    deadline = time.monotonic() + timeout_s
    last = None
    while time.monotonic() < deadline:
        try:
            last = fn()
            if last:
                return last
        except (urllib.error.URLError, ConnectionError, OSError) as e:
            last = e
        time.sleep(poll_s)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what} (last: {last!r})")


class Browser:
    """A headless Chromium session through chromedriver (W3C WebDriver)."""

    def __init__(self, chromium, chromedriver):
        port = free_port()
        self.proc = subprocess.Popen([chromedriver, f"--port={port}"],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.base = f"http://127.0.0.1:{port}"
        wait_for("chromedriver", lambda: http_json("GET", self.base + "/status")["value"]["ready"], 20)
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium, "args": [
                "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1400,900"]}}}}
        self.session = http_json("POST", self.base + "/session", caps, timeout=60)["value"]["sessionId"]

    def cmd(self, method, path, body=None):
        return http_json(method, f"{self.base}/session/{self.session}{path}", body)["value"]

    def go(self, url):
        self.cmd("POST", "/url", {"url": url})

    def js(self, script):
        return self.cmd("POST", "/execute/sync", {"script": script, "args": []})

    def screenshot(self, path):
        with open(path, "wb") as f:
            f.write(base64.b64decode(self.cmd("GET", "/screenshot")))
        print(f"screenshot: {path}")

    def close(self):
        try:
            http_json("DELETE", f"{self.base}/session/{self.session}", timeout=10)
        except Exception:  # noqa: BLE001 - best effort at the end
            pass
        self.proc.terminate()
        self.proc.wait(timeout=10)


# What the page shows, read from the DOM.
DOM_STATE = """
const q = (s) => Array.from(document.querySelectorAll(s));
return {
  state: document.body.dataset.state || '',
  verdict: document.body.dataset.verdict || '',
  replay: document.body.dataset.replay || '',
  t: Number(document.getElementById('time').dataset.t),
  time_text: document.getElementById('time').textContent,
  scenario: document.getElementById('map').dataset.scenario || '',
  scenarios: document.getElementById('scenario-select').options.length,
  vessels: q('#map polygon.vessel').map((e) => e.getAttribute('data-id')),
  rings: q('#map circle.ring').map((e) => e.classList[1]),
  alerts: q('#map polygon.vessel, #encounters td.alert-cell span')
            .map((e) => Array.from(e.classList).filter((c) => c.startsWith('alert-'))).flat(),
  rows: q('#encounters tbody tr').length,
  verdict_rows: q('#verdict-table tr').length,
};
"""


def select(browser, element_id, value):
    browser.js(f"""const s = document.getElementById('{element_id}');
s.value = {json.dumps(value)}; s.dispatchEvent(new Event('change'));""")


def check_live(browser, args, build, out, env):
    port = free_port()
    run = subprocess.Popen(
        [f"{build}/bin/roadtest", "run", "--suite", f"{args.source}/scenarios/canonical.json",
         "--vessel", f"'{build}/bin/roadtest-reference-vessel' --behavior ignore",
         "--profile", f"{args.source}/reports/profiles/development.json",
         "--out", out, "--insecure", f"--view={port}", "--view-linger", "120"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        url = f"http://127.0.0.1:{port}/"
        wait_for("the live view to listen", lambda: http_json("GET", url + "config.json")["mode"] == "live", 60)
        browser.go(url)
        # Lock-step runs the 15 scenarios in seconds; the page gets every
        # event since the start, so it ends with the verdict.
        s = wait_for("the verdict in the page", lambda: (lambda d: d if d["verdict"] else None)(browser.js(DOM_STATE)), 120)
        assert s["verdict"] == "FAIL", s  # the vessel ignores every contact
        assert s["scenarios"] == 15, s
        assert s["verdict_rows"] == 12, s  # a header and categories I to XI
        select(browser, "scenario-select", "crossing-give-way-0")
        s = wait_for("crossing-give-way-0 drawn",
                     lambda: (lambda d: d if d["scenario"] == "crossing-give-way-0" and d["vessels"] else None)(browser.js(DOM_STATE)), 10)
        assert sorted(s["vessels"]) == ["c1", "reference-vessel"], s
        assert s["rings"] == ["ring-detect", "ring-pref", "ring-min", "ring-nm", "ring-col"], s
        # Ignoring a give-way duty, it runs into the contact: range < R_col, red.
        assert "alert-red" in s["alerts"], s
        assert s["rows"] >= 1, s
        browser.screenshot(f"{build}/view-live.png")
        print(f"live: {len(s['vessels'])} vessels, rings {s['rings']}, alerts {sorted(set(s['alerts']))}, verdict {s['verdict']}")
    finally:
        run.send_signal(signal.SIGINT)  # ends the linger (run forwards it to the evaluator)
        try:
            text, _ = run.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            run.kill()
            text, _ = run.communicate()
    assert f"view: http://127.0.0.1:{port}/" in text, text
    assert run.returncode == 1, (run.returncode, text[-2000:])  # FAIL


def serve(cmd, env):
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return proc


def stop(proc):
    proc.send_signal(signal.SIGINT)
    try:
        out, _ = proc.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
    assert proc.returncode == 0, (proc.returncode, out)
    return out


def check_replay(browser, build, out, env):
    port = free_port()
    proc = serve([f"{build}/bin/roadtest", "view", out, "--port", str(port), "--serve-s", "180"], env)
    try:
        url = f"http://127.0.0.1:{port}/"
        doc = wait_for("the replay server", lambda: http_json("GET", url + "replay.json"), 30)
        first = doc["scenarios"][0]
        browser.go(url)
        wait_for("the replay page", lambda: browser.js(DOM_STATE)["state"] == "replay", 20)
        select(browser, "speed", "100")
        browser.js("document.getElementById('play').click();")
        span = first["t1"] - first["t0"]
        s = wait_for("the replay's end", lambda: (lambda d: d if d["replay"] == "ended" else None)(browser.js(DOM_STATE)), span / 100 + 30)
        # Ended at the end of the scenario's tracks (to the 0.1 s the page shows).
        assert abs(s["t"] - round(first["t1"], 1)) < 0.051, (s, first["t1"])
        assert s["vessels"], s
        browser.screenshot(f"{build}/view-replay.png")
        # Jump to the first listed CPA: the time is that encounter's t_cpa.
        enc = next(e for e in first["encounters"] if e["vessel"] == first["vut"])
        browser.js("const j = document.getElementById('jump'); j.selectedIndex = 1; j.dispatchEvent(new Event('change'));")
        s = wait_for("the jump to a CPA", lambda: (lambda d: d if abs(d["t"] - round(enc["t_cpa"], 1)) < 0.051 else None)(browser.js(DOM_STATE)), 10)
        print(f"replay: {first['id']} played to its end at x100; jumped to the CPA at t = {s['t']} s")
    finally:
        stop(proc)


def check_ais(browser, args, build, tmp, env):
    ais = f"{args.source}/tests/data/ais_kystverket_gap.csv"
    ev = f"{tmp}/ais-evaluation.json"
    r = subprocess.run([f"{build}/bin/roadtest", "evaluate", ais, "--json", ev], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
    assert r.returncode == 0, r.stdout  # two vessels, two encounter perspectives
    port = free_port()
    proc = serve([f"{build}/bin/roadtest", "view", "--tracks", ais, "--evaluation", ev,
                  "--port", str(port), "--serve-s", "120"], env)
    try:
        url = f"http://127.0.0.1:{port}/"
        doc = wait_for("the AIS replay server", lambda: http_json("GET", url + "replay.json"), 30)
        assert doc["utc_start"], doc["utc_start"]
        browser.go(url)
        wait_for("the AIS replay page", lambda: browser.js(DOM_STATE)["state"] == "replay", 20)
        assert len(doc["scenarios"][0]["encounters"]) == 2, doc["scenarios"][0]["encounters"]
        browser.js("const j = document.getElementById('jump'); j.selectedIndex = 1; j.dispatchEvent(new Event('change'));")
        # The first encounter's CPA: 1100.0 s after the file's first report
        # (2020-01-01T00:00:00Z), so 00:18:20 UTC.
        enc = doc["scenarios"][0]["encounters"][0]
        assert abs(enc["t_cpa"] - 1100.0) < 0.01, enc["t_cpa"]
        s = wait_for("the AIS replay at the CPA", lambda: (lambda d: d if d["t"] == 1100.0 and len(d["vessels"]) >= 2 else None)(browser.js(DOM_STATE)), 10)
        assert s["time_text"] == "t = 1100.0 s (2020-01-01T00:18:20Z)", s
        browser.screenshot(f"{build}/view-ais.png")
        print(f"ais: {len(s['vessels'])} vessels at {s['time_text']}")
    finally:
        stop(proc)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--source", required=True)
    args = p.parse_args()
    build = os.path.abspath(args.build)
    chromium = shutil.which("chromium")
    chromedriver = shutil.which("chromedriver")
    if not chromium or not chromedriver:
        print("SKIPPED: chromium or chromedriver is not installed (scripts/install-deps installs both)")
        return SKIP
    try:
        browser = Browser(chromium, chromedriver)
    except Exception as e:  # noqa: BLE001 - any failure to start the browser is the skip reason
        print(f"SKIPPED: Chromium cannot start here: {e}")
        return SKIP
    tmp = tempfile.mkdtemp(prefix="view-browser-")
    env = dict(os.environ, XDG_CONFIG_HOME=f"{tmp}/config")
    try:
        out = f"{tmp}/run"
        check_live(browser, args, build, out, env)
        check_replay(browser, build, out, env)
        check_ais(browser, args, build, tmp, env)
    finally:
        browser.close()
        shutil.rmtree(tmp, ignore_errors=True)
    print("view_browser_test: live view, run replay and AIS replay all rendered as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main())

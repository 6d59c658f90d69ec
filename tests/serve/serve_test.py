#!/usr/bin/env python3
"""accelcal serve against a campaign as it runs: `sim-server`, `run` and `serve` as three
processes, the JSON endpoints read with urllib and the pages rendered by headless Chromium.

usage: serve_test.py --accelcal BIN --source DIR --work DIR [--chromium BIN]

Checks (issue 20): during the campaign two reads of /api/runs/1 a second apart show the reading
count rising, the chamber's soak is in the run's document, and Chromium shows the live run page
and the run list with no console message, the run's unit and step in the rendered DOM; a unit
name and an *IDN? reply holding markup are shown as text and nothing of them runs; after the
run the page shows the finished result with the same K1 per run as `fit --db --json`, bit for
bit; the report and the unit's history are served; only GET and HEAD are answered; too many
headers and a body are refused; 40 clients at once are all answered; a non-loopback bind without
a token is refused, a token is checked on every request (401 without, 200 with); SIGTERM stops
the server cleanly. Every process is bounded in time; all traffic goes to 127.0.0.1.
Exit 0 when everything holds, 1 otherwise."""

import argparse
import concurrent.futures
import html.parser
import json
import os
import random
import re
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "report"))
from render_report import chromium, console_messages  # noqa: E402

FAILURES = []
# Markup a unit name and an instrument's reply might hold: if any of it ran, the page's body
# would carry data-pwned.
UNIT = "001<script>document.body.setAttribute('data-pwned','unit')</script>"
# (An *IDN? reply has four comma-separated fields: no comma in the markup.)
IDN = "EVIL<img src=x onerror=\"document.body.dataset.pwned=1\">,34401A,0,1"


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        FAILURES.append(what)
    return ok


def free_port_pair():
    for _ in range(50):
        port = random.randint(20000, 60000)
        try:
            for p in (port, port + 1):
                with socket.socket() as s:
                    s.bind(("127.0.0.1", p))
            return port
        except OSError:
            continue
    raise RuntimeError("no two free ports on 127.0.0.1")


def get(url, headers=None, method="GET", data=None, timeout=20):
    """(status, headers, body) of one request."""
    req = urllib.request.Request(url, headers=headers or {}, method=method, data=data)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, dict(r.headers), r.read()
    except urllib.error.HTTPError as e:
        return e.code, dict(e.headers), e.read()


def get_json(url, **kw):
    status, _, body = get(url, **kw)
    return status, json.loads(body)


class Dom(html.parser.HTMLParser):
    """The visible text of a DOM dump, its elements' names and the attributes of some."""

    def __init__(self):
        super().__init__()
        self.text, self.tags, self.skip, self.body, self.values = [], [], 0, {}, []
        self.rows = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.tags.append(tag)
        if tag in ("script", "style"):
            self.skip += 1
        if tag == "body":
            self.body = a
        if tag == "tr" and "fit" in (a.get("class") or "").split():
            self.rows.append({"run": int(a["data-run"]), "cells": []})
        if tag == "td" and self.rows and "data-value" in a:
            self.rows[-1]["cells"].append(float(a["data-value"]))

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self.skip -= 1

    def handle_data(self, data):
        if not self.skip:
            self.text.append(data)

    def visible(self):
        return re.sub(r"\s+", " ", "".join(self.text))


def render(binary, url, out_dir, name):
    """The DOM after the page's scripts ran (polls included: 5 s of virtual time), and the
    console messages."""
    rc, out, err = chromium(binary, ["--enable-logging=stderr", "--v=0",
                                     "--virtual-time-budget=5000", "--dump-dom"], url)
    with open(os.path.join(out_dir, name + ".html"), "w") as f:
        f.write(out)
    dom = Dom()
    dom.feed(out)
    return rc, dom, console_messages(err)


def station_file(source, work, port):
    text = open(os.path.join(source, "examples/station/simulated-001.toml")).read()
    text = text.replace("127.0.0.1:5025", f"127.0.0.1:{port}")
    text = text.replace("127.0.0.1:5026", f"127.0.0.1:{port + 1}")
    text = re.sub(r"time_scale = \d+", "time_scale = 40", text)
    idn = IDN.replace("\\", "\\\\").replace('"', '\\"')
    text = text.replace("[simulator.dmm]\n", f'[simulator.dmm]\nidentity = "{idn}"\n')
    path = os.path.join(work, "station.toml")
    open(path, "w").write(text)
    return path


def plan_file(source, work):
    text = open(os.path.join(source, "examples/station/campaign-001.toml")).read()
    unit = UNIT.replace('"', '\\"')
    text = text.replace('unit = "001"', f'unit = "{unit}"\ntemperatures_C = [25]')
    # 0.5 s a step at the station's time scale 40: 32 steps last long enough to be watched.
    text = re.sub(r"settle_s = \d+", "settle_s = 20", text)
    path = os.path.join(work, "plan.toml")
    open(path, "w").write(text)
    return path


def start_serve(accelcal, args, log_path):
    log = open(log_path, "w")
    p = subprocess.Popen([accelcal, "serve", *args], stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 20
    while time.time() < deadline:
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", open(log_path).read())
        if m:
            return p, f"http://127.0.0.1:{m.group(1)}"
        if p.poll() is not None:
            break
        time.sleep(0.05)
    p.kill()
    raise RuntimeError("serve did not start: " + open(log_path).read())


def stop(p, sig=signal.SIGTERM, seconds=10):
    if p.poll() is None:
        p.send_signal(sig)
    try:
        return p.wait(timeout=seconds)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
        return None


def wait_for(predicate, seconds, step=0.1):
    deadline = time.time() + seconds
    while time.time() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(step)
    return None


def live_checks(args, base, db):
    # The run list as a LIMS reads it, while the campaign runs.
    def running_with_readings():
        status, runs = get_json(base + "/api/runs")
        return runs if status == 200 and runs and runs[0]["readings"] > 0 else None

    def soaking():
        _, run = get_json(base + "/api/runs/1")
        return run if run["chamber"] and run["chamber"]["state"] == "soaking" else None

    soak = wait_for(soaking, 60)
    if check(soak is not None, "the run's document shows the chamber soaking"):
        c = soak["chamber"]
        check(c["set_point_C"] == 25 and abs(c["distance_C"] - (c["temperature_C"] - 25)) < 1e-9,
              f"... at its set point, with its distance: {c}")
        rc, dom, console = render(args.chromium, base + "/runs/1", args.work, "run-soaking")
        check("soaking at 25 °C" in dom.visible(), "the live page shows the soak")
    runs = wait_for(running_with_readings, 90)
    if not check(runs is not None, "GET /api/runs lists the run with readings while it runs"):
        return
    r = runs[0]
    check(all(k in r for k in ("id", "unit", "status", "readings", "planned_readings")),
          f"... with id, unit, status, readings, planned_readings: {r}")
    check(r["unit"] == UNIT and r["planned_readings"] == 320, "... the unit as stored, 320 planned")
    _, first = get_json(base + "/api/runs/1")
    time.sleep(1.0)
    _, second = get_json(base + "/api/runs/1")
    check(first["status"] == "running" and second["status"] == "running"
          and second["readings"] > first["readings"],
          f"two reads a second apart: readings {first['readings']} then {second['readings']}")
    check(second["progress"]["current"] is not None and second["progress"]["eta_s"] is not None,
          f"... with the current step and an ETA: {second['progress']}")

    rc, dom, console = render(args.chromium, base + "/runs/1", args.work, "run-live")
    text = dom.visible()
    check(rc == 0 and not console, f"the live run page loads with no console message {console}")
    check(UNIT in text, "... and shows the unit, its markup as text")
    check(re.search(r"step \d+ of 32", text) is not None, "... and the step now measured")
    check("data-pwned" not in dom.body, "... nothing of the unit's or *IDN?'s markup ran")
    check("img" not in dom.tags, "... no element made of them")
    check(IDN in text, "... the *IDN? reply shown as text")
    check(dom.tags.count("script") == 2, "... the page's own two scripts only")
    rc, dom, console = render(args.chromium, base + "/", args.work, "run-list")
    text = dom.visible()
    check(rc == 0 and not console, f"the run list loads with no console message {console}")
    check(UNIT in text and "running" in text, "... and shows the run's unit and status")
    check("data-pwned" not in dom.body and "img" not in dom.tags, "... no markup of them ran")


def finished_checks(args, base, db):
    def complete():
        _, run = get_json(base + "/api/runs/1")
        return run if run["status"] == "complete" else None

    run = wait_for(complete, 120, 0.5)
    if not check(run is not None, "the run completes"):
        return
    check(run["results"]["preliminary"] is False and len(run["results"]["fit"]["fits"]) == 8,
          "its results are final: 8 tumbles")
    fit = subprocess.run([args.accelcal, "fit", "--db", db, "--run", "1", "--json"],
                         capture_output=True, timeout=60)
    expected = {f["run"]: f["k1_mA_per_g"] for f in json.loads(fit.stdout)["fits"]}
    rc, dom, console = render(args.chromium, base + "/runs/1", args.work, "run-finished")
    check(rc == 0 and not console, f"the finished run's page loads with no console message {console}")
    shown = {row["run"]: row["cells"][0] for row in dom.rows}
    check(len(expected) == 8 and shown == expected,
          f"the page's K1 per run equals fit --db's, bit for bit: {shown} vs {expected}")
    check("Preliminary" not in dom.visible(), "... and is not marked preliminary")
    status, _, body = get(base + "/runs/1/report", timeout=120)
    check(status == 200 and b"accelcal-report-data" in body, "the finished run's report is served")
    status, _, body = get(base + "/units/" + urllib.parse.quote(UNIT, safe="") + "/history")
    check(status == 200 and b"<html" in body, "the unit's history page is served")


def request_bounds(base):
    status, _, _ = get(base + "/api/runs", method="POST", data=b"x")
    check(status == 405, f"POST is refused: {status}")
    status, _, _ = get(base + "/api/runs", method="DELETE")
    check(status == 405, f"DELETE is refused: {status}")
    status, body = get_json(base + "/api/runs/999")
    check(status == 404 and "error" in body, f"an unknown run is 404 with a reason: {body}")
    many = {f"X-Header-{i}": "1" for i in range(100)}
    status, _, _ = get(base + "/api/runs", headers=many)
    check(status == 431, f"100 header fields are refused: {status}")
    status, _, _ = get(base + "/api/runs", headers={"Content-Length": "5"}, data=b"hello")
    check(status in (405, 413), f"a GET with a body is refused: {status}")
    status, _, _ = get(base + "/" + "a" * 10000)
    check(status == 414, f"a request line over 8 KiB is refused: {status}")
    with concurrent.futures.ThreadPoolExecutor(40) as pool:
        codes = list(pool.map(lambda _: get(base + "/api/runs", timeout=30)[0], range(40)))
    check(all(c in (200, 503) for c in codes) and 200 in codes,
          f"40 clients at once are all answered (200 or 503): {sorted(set(codes))}")
    # A page of another site whose name was rebound to this address (DNS rebinding).
    status, _, body = get(base + "/api/runs", headers={"Host": "evil.example"})
    check(status == 421 and b'"unit"' not in body,
          f"a foreign Host is answered 421, without the runs: {status}")
    port = base.rsplit(":", 1)[1].strip("/")
    status, _, _ = get(base + "/api/runs", headers={"Host": "localhost:" + port})
    check(status == 200, f"Host localhost is answered: {status}")
    status, headers, _ = get(base + "/")
    check("default-src 'none'" in headers.get("Content-Security-Policy", ""),
          "pages carry a Content-Security-Policy that loads nothing from elsewhere")


def token_checks(args, db):
    r = subprocess.run([args.accelcal, "serve", "--db", db, "--bind", "0.0.0.0", "--port", "0"],
                       capture_output=True, text=True, timeout=30)
    check(r.returncode == 2 and "--token-file" in r.stderr,
          f"a non-loopback bind without a token is refused (exit {r.returncode}): {r.stderr.strip()}")
    token_file = os.path.join(args.work, "token")
    token = "a3f9c0d2e4b6a8c0d2e4f6a8b0c2d4e6"
    open(token_file, "w").write(token + "\n")
    p, base = start_serve(args.accelcal, ["--db", db, "--port", "0", "--token-file", token_file],
                          os.path.join(args.work, "serve-token.log"))
    try:
        status, _, _ = get(base + "/api/runs")
        check(status == 401, f"without the token: {status}")
        status, _, _ = get(base + "/api/runs", headers={"Authorization": "Bearer wrong" + token})
        check(status == 401, f"with a wrong token: {status}")
        status, _, _ = get(base + "/api/runs", headers={"Authorization": "Bearer " + token})
        check(status == 200, f"with the token in the Authorization header: {status}")
        status, _, body = get(base + "/runs/1?token=" + token)
        check(status == 200 and f"?token={token}".encode() in body,
              f"with ?token= (a browser's link), the page's own requests carry it: {status}")
    finally:
        check(stop(p) == 0, "the server with a token stops on SIGTERM with exit status 0")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--accelcal", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--chromium", default="chromium")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    db = os.path.join(args.work, "runs.db")
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(db + suffix):
            os.remove(db + suffix)
    port = free_port_pair()
    station = station_file(args.source, args.work, port)
    plan = plan_file(args.source, args.work)
    procs = []
    try:
        sim = subprocess.Popen([args.accelcal, "sim-server", "--station", station, "--port",
                                str(port), "--duration-s", "240"],
                               stdout=open(os.path.join(args.work, "sim.log"), "w"),
                               stderr=subprocess.STDOUT)
        procs.append(sim)
        if not wait_for(lambda: "DMM on" in open(os.path.join(args.work, "sim.log")).read(), 10):
            check(False, "sim-server starts")
            return 1
        run = subprocess.Popen([args.accelcal, "run", plan, "--station", station, "--db", db],
                               stdout=open(os.path.join(args.work, "run.log"), "w"),
                               stderr=subprocess.STDOUT)
        procs.append(run)
        if not wait_for(lambda: os.path.exists(db), 20):
            check(False, "run creates its database")
            return 1
        serve, base = start_serve(args.accelcal, ["--db", db, "--port", "0", "--poll-ms", "500"],
                                  os.path.join(args.work, "serve.log"))
        procs.append(serve)
        live_checks(args, base, db)
        finished_checks(args, base, db)
        check(run.wait(timeout=120) == 0, "the run ends with exit status 0")
        request_bounds(base)
        check(stop(serve) == 0, "serve stops on SIGTERM with exit status 0")
        check("stopped" in open(os.path.join(args.work, "serve.log")).read(), "... and says so")
        token_checks(args, db)
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())

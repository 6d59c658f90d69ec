#!/usr/bin/env python3
"""Renders an accelcal HTML report in headless Chromium, as a user's browser would, to a PNG
and to a PDF (A4, the report's print style), and checks the rendered page: no console message
at all (the report has no scripts, so any message is an error: a failed load, a parse error),
every expected chart present in the DOM with data drawn, the expected numbers in the text, and a
PNG and a PDF that are not blank.

usage: render_report.py --chromium BIN --html REPORT --out DIR
                        [--expect-charts ID,...] [--expect-text TEXT ...]
A control page that writes to the console is rendered first: the check must see it, or it
could not fail. Chromium runs with the flags for a closed network and a fresh profile; each run
is bounded (90 s). Exit 0 when everything holds, 1 otherwise."""

import argparse
import html.parser
import os
import re
import struct
import subprocess
import sys
import tempfile

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--disable-default-apps", "--mute-audio"]


def chromium(binary, extra, url):
    with tempfile.TemporaryDirectory(prefix="accelcal-chromium-") as profile:
        cmd = [binary, *FLAGS, f"--user-data-dir={profile}", *extra, url]
        r = subprocess.run(cmd, capture_output=True, timeout=90)
    return r.returncode, r.stdout.decode("utf-8", "replace"), r.stderr.decode("utf-8", "replace")


def console_messages(stderr):
    return [line for line in stderr.splitlines() if ":CONSOLE" in line]


class Dom(html.parser.HTMLParser):
    """The charts (svg.chart: id -> data elements) and the visible text of a DOM dump."""

    def __init__(self):
        super().__init__()
        self.charts, self.text, self.current, self.skip = {}, [], [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag in ("script", "style"):
            self.skip += 1
        if tag == "svg" and "chart" in (a.get("class") or "").split():
            self.current.append(a.get("id", ""))
            self.charts[a.get("id", "")] = 0
        elif self.current and "data" in (a.get("class") or "").split():
            self.charts[self.current[-1]] += 1

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self.skip -= 1
        if tag == "svg" and self.current:
            self.current.pop()

    def handle_data(self, data):
        if not self.skip:
            self.text.append(data)


def png_size(path):
    """(width, height) of a PNG, or (0, 0) for a file that is not one."""
    data = open(path, "rb").read(24)
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return 0, 0
    return struct.unpack(">II", data[16:24])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--chromium", default="chromium")
    p.add_argument("--html", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--expect-charts", default="")
    p.add_argument("--expect-text", action="append", default=[])
    p.add_argument("--height", type=int, default=7200,
                   help="of the screenshot, px: a short report (one static test) needs less")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    problems = []

    # The control: a page that logs to the console must be caught.
    control = os.path.join(a.out, "console-control.html")
    with open(control, "w") as f:
        f.write("<!DOCTYPE html><html><head><title>control</title></head><body>"
                "<script>console.error('control message')</script></body></html>")
    _, _, err = chromium(a.chromium, ["--enable-logging=stderr", "--v=0", "--dump-dom"],
                         "file://" + os.path.abspath(control))
    if not any("control message" in m for m in console_messages(err)):
        problems.append("the console check saw nothing from the control page: it cannot work")

    url = "file://" + os.path.abspath(a.html)
    rc, dom, err = chromium(a.chromium, ["--enable-logging=stderr", "--v=0", "--dump-dom"], url)
    if rc != 0:
        problems.append(f"chromium --dump-dom exited {rc}: {err[-400:]}")
    for m in console_messages(err):
        problems.append(f"console: {m}")
    parser = Dom()
    parser.feed(dom)
    text = " ".join(" ".join(parser.text).split())
    for cid in [c for c in a.expect_charts.split(",") if c]:
        if cid not in parser.charts:
            problems.append(f"chart {cid} not in the rendered page (have: {sorted(parser.charts)})")
        elif parser.charts[cid] == 0:
            problems.append(f"chart {cid} is empty")
    for t in a.expect_text:
        if t not in text:
            problems.append(f"'{t}' does not appear in the rendered page")

    png = os.path.abspath(os.path.join(a.out, "report.png"))
    pdf = os.path.abspath(os.path.join(a.out, "report.pdf"))
    blank_html = os.path.join(a.out, "blank.html")
    blank_png = os.path.join(a.out, "blank.png")
    with open(blank_html, "w") as f:
        f.write("<!DOCTYPE html><html><head><title>blank</title></head><body></body></html>")
    for f in (png, pdf, blank_png):
        if os.path.exists(f):
            os.remove(f)
    shot = [f"--window-size=900,{a.height}", "--hide-scrollbars"]
    chromium(a.chromium, [f"--screenshot={png}", *shot], url)
    chromium(a.chromium, [f"--screenshot={blank_png}", *shot], "file://" + os.path.abspath(blank_html))
    chromium(a.chromium, [f"--print-to-pdf={pdf}", "--no-pdf-header-footer"], url)
    if not os.path.exists(png) or not os.path.exists(blank_png):
        problems.append("no PNG written")
    else:
        # A blank page of the same size compresses to almost nothing; a drawn one does not.
        w, h = png_size(png)
        size, blank = os.path.getsize(png), os.path.getsize(blank_png)
        print(f"report PNG: {png} ({w} x {h} px, {size} bytes; a blank page: {blank} bytes)")
        if (w, h) == (0, 0) or size < 10 * blank:
            problems.append(f"the PNG looks blank ({size} bytes against {blank} for a blank page)")
    if not os.path.exists(pdf):
        problems.append("no PDF written")
    else:
        data = open(pdf, "rb").read()
        pages = len(re.findall(rb"/Type\s*/Page[^s]", data))
        a4 = re.search(rb"/MediaBox\s*\[\s*0\s+0\s+59[45]\.?\d*\s+84[12]\.?\d*", data) is not None
        print(f"report PDF: {pdf} ({pages} pages, A4: {a4})")
        if not data.startswith(b"%PDF") or pages < 1:
            problems.append("the PDF has no pages")
        if not a4:
            problems.append("the PDF pages are not A4")

    for line in problems:
        print(f"{a.html}: {line}")
    if not problems:
        print(f"{a.html}: rendered: charts {parser.charts}, {len(a.expect_text)} numbers found")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

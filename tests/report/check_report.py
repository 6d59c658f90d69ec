#!/usr/bin/env python3
"""Checks an accelcal HTML report without a browser: it parses as XML (so as HTML too), has no
external reference of any kind, every chart is there and has data, and the numbers shown are the
numbers of the JSON document embedded in it.

usage: check_report.py REPORT.html [--expect-charts ID,ID,...]
Exit status 0 when every check holds, 1 otherwise (each failure printed)."""

import argparse
import json
import re
import sys
import xml.etree.ElementTree as ET

XHTML = "{http://www.w3.org/1999/xhtml}"
SVG = "{http://www.w3.org/2000/svg}"
# Attributes that make a browser fetch something; only in-document fragments (#id) are allowed.
FETCHING = {"src", "href", "{http://www.w3.org/1999/xlink}href", "action", "data", "poster",
            "srcset", "background", "formaction", "manifest"}
FORBIDDEN = {"link", "img", "iframe", "object", "embed", "audio", "video", "source", "base",
             "image", "use", "foreignObject", "frame"}


def local(tag):
    return tag.split("}", 1)[-1]


def css_problems(text, where):
    out = []
    if "@import" in text:
        out.append(f"{where}: @import")
    for m in re.finditer(r"url\(\s*['\"]?([^)'\"]*)", text):
        if not m.group(1).startswith("#"):
            out.append(f"{where}: url({m.group(1)})")
    return out


def check(path, expect_charts):
    problems = []
    raw = open(path, encoding="utf-8").read()
    try:
        root = ET.fromstring(raw.split("\n", 1)[1] if raw.startswith("<!DOCTYPE") else raw)
    except ET.ParseError as e:
        return [f"{path}: not well-formed: {e}"], {}
    for el in root.iter():
        name = local(el.tag)
        if name in FORBIDDEN:
            problems.append(f"element <{name}> (fetches or embeds content)")
        if name == "script" and (el.get("src") is not None or el.get("type") != "application/json"):
            problems.append("a <script> that is not an inline JSON data island")
        for attr, value in el.attrib.items():
            if attr in FETCHING and not value.startswith("#"):
                problems.append(f"<{name} {local(attr)}=\"{value}\">")
            if attr == "style":
                problems += css_problems(value, f"<{name} style>")
            if attr.startswith("on"):
                problems.append(f"<{name} {attr}> (an event handler)")
        if name == "style":
            problems += css_problems(el.text or "", "<style>")
    for m in re.finditer(r"(https?:)?//[A-Za-z0-9.-]+\.[a-z]{2,}", raw):
        if m.group(0) not in ("http://www.w3.org", "//www.w3.org"):
            problems.append(f"an address in the file: {m.group(0)}")

    charts = {}
    for svg in root.iter(SVG + "svg"):
        cid = svg.get("id", "")
        data = [e for e in svg.iter() if "data" in (e.get("class") or "").split()]
        charts[cid] = len(data)
        if svg.find(SVG + "title") is None or not (svg.find(SVG + "title").text or "").strip():
            problems.append(f"chart {cid}: no title")
        if int(svg.get("data-points", "0")) <= 0 or not data:
            problems.append(f"chart {cid}: no data drawn")
    for cid in expect_charts:
        if cid not in charts:
            problems.append(f"chart {cid} missing (charts: {', '.join(charts)})")
    # Every chart has a caption: a <figcaption> in the figure around it.
    for fig in root.iter(XHTML + "figure"):
        if fig.find(XHTML + "figcaption") is None:
            problems.append("a figure without a caption")

    island = None
    for el in root.iter(XHTML + "script"):
        if el.get("id") == "accelcal-report-data":
            island = json.loads(el.text)
    if island is None:
        return problems + ["no embedded JSON document"], charts

    # Shown numbers against the document: each value span is its JSON number rounded.
    checked = 0
    for span in root.iter(XHTML + "span"):
        path = span.get("data-path")
        if path is None:
            continue
        # A static test's number: its place in the document, e.g. warm_up.runs.0.time_constant_s.
        value = island
        for part in path.split("."):
            value = value[int(part)] if isinstance(value, list) else value.get(part)
        shown = span.text.strip()
        decimals = len(shown.split(".")[1]) if "." in shown else 0
        if value is None or abs(float(shown) - value) > 0.5 * 10.0 ** (-decimals) * (1 + 1e-9):
            problems.append(f"shown {path} = {shown} is not the document's {value}")
        checked += 1
    summaries = island["fit"]["summaries"] if island.get("fit") else []
    for span in root.iter(XHTML + "span"):
        key = span.get("data-key")
        if key is None:
            continue
        shown = span.text.strip()
        decimals = len(shown.split(".")[1]) if "." in shown else 0
        half = 0.5 * 10.0 ** (-decimals) * (1 + 1e-9)
        if key == "U_K1":
            budget = island["budget"]
            at = budget["unit_monte_carlo"]["budget"] if budget.get("unit_monte_carlo") \
                else budget["proper_budget"]
            k1 = [o for o in at["outputs"] if o["name"] == "K1"][0]
            candidates = [k1["expanded_uncertainty"]]
            half = 10.0 ** (-decimals)  # U is rounded up or to nearest at two digits
        elif key.startswith("U_mean_") or key.startswith("U_run_"):
            mean = key.startswith("U_mean_")
            quantity = key[len("U_mean_"):] if mean else key[len("U_run_"):]
            part = "mean_uncertainty" if mean else "one_run"
            candidates = [s[part]["expanded_uncertainty"] for s in summaries
                          if s["quantity"] == quantity and s.get(part)]
            half = 10.0 ** (-decimals)
        else:
            candidates = [s["mean"] for s in summaries if s["quantity"] == key]
        if not any(abs(float(shown) - c) <= half for c in candidates):
            problems.append(f"shown {key} = {shown} is none of the document's {candidates}")
        checked += 1
    if checked == 0:
        problems.append("no numbers to check against the document")
    return problems, {"charts": charts, "numbers_checked": checked}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("report")
    p.add_argument("--expect-charts", default="")
    a = p.parse_args()
    expect = [c for c in a.expect_charts.split(",") if c]
    problems, info = check(a.report, expect)
    for line in problems:
        print(f"{a.report}: {line}")
    if not problems:
        print(f"{a.report}: ok: {json.dumps(info)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#include "accelcal/live/pages_json.hpp"

#include <fmt/format.h>

#include "accelcal/report/page.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/report/svg_chart.hpp"

namespace accelcal::live {

namespace {

constexpr const char* kStyle = R"CSS(
body { font-family: "DejaVu Sans", sans-serif; margin: 1.5em auto; max-width: 72em; color: #222;
       padding: 0 1em; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.15em; margin-top: 1.4em; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border-bottom: 1px solid #ccc; padding: 0.25em 0.7em; text-align: left; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
.status { font-weight: bold; padding: 0.1em 0.5em; border-radius: 0.3em; }
.status-running { background: #dbeafe; } .status-complete { background: #dcfce7; }
.status-interrupted { background: #fef3c7; } .status-failed { background: #fee2e2; }
.note { color: #555; } .fault td { background: #fff1f2; }
#updated { color: #777; font-size: 0.9em; }
dl { display: grid; grid-template-columns: max-content auto; gap: 0.2em 1em; }
dt { color: #555; } dd { margin: 0; }
progress { width: 20em; }
.events { max-height: 24em; overflow-y: auto; }
svg text { font-size: 11px; fill: #444; }
)CSS";

// Helpers both pages use: the document island, text-only elements, links that carry the query,
// durations, and the polling of a JSON endpoint.
constexpr const char* kCommonScript = R"JS(
"use strict";
const island = JSON.parse(document.getElementById("accelcal-data").textContent);
const config = island.config;
function el(tag, text, cls) {
  const e = document.createElement(tag);
  if (text !== undefined && text !== null) e.textContent = String(text);
  if (cls) e.className = cls;
  return e;
}
function set(id, text) { document.getElementById(id).textContent = text === null || text === undefined ? "—" : String(text); }
function link(href, text) { const a = el("a", text); a.href = href + config.query; return a; }
function clock(s) {
  if (s === null || s === undefined) return "—";
  s = Math.max(0, Math.round(s));
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), x = s % 60;
  return (h ? h + " h " : "") + (h || m ? m + " min " : "") + x + " s";
}
function sig(v, n) { return v === null || v === undefined ? "—" : Number(v).toPrecision(n); }
function number(v, n) {
  const td = el("td", sig(v, n), "number");
  if (v !== null && v !== undefined) td.dataset.value = String(v);
  return td;
}
function row(cells) { const tr = el("tr"); for (const c of cells) tr.append(typeof c === "object" ? c : el("td", c)); return tr; }
function table(headings, rows) {
  const t = el("table"), head = el("thead"), body = el("tbody"), tr = el("tr");
  for (const h of headings) tr.append(el("th", h));
  head.append(tr); t.append(head, body);
  for (const r of rows) body.append(r);
  return t;
}
function poll(url, render) {
  const mark = document.getElementById("updated");
  let busy = false;
  setInterval(async () => {
    if (busy) return;
    busy = true;
    try {
      const r = await fetch(url + config.query, { cache: "no-store" });
      if (r.ok) {
        render(await r.json());
        mark.textContent = "updated " + new Date().toLocaleTimeString();
      } else {
        mark.textContent = "the server answered " + r.status + "; retrying";
      }
    } catch (e) {
      mark.textContent = "the server does not answer; retrying";
    }
    busy = false;
  }, config.poll_ms);
}
)JS";

constexpr const char* kListScript = R"JS(
function render(runs) {
  const rows = runs.map(r => {
    const pct = r.planned_readings > 0 ? " (" + Math.round(100 * r.readings / r.planned_readings) + " %)" : "";
    const status = el("td"); status.append(el("span", r.status, "status status-" + r.status));
    const run = el("td"); run.append(link("/runs/" + r.id, "run " + r.id));
    const unit = el("td"); unit.append(link("/units/" + encodeURIComponent(r.unit) + "/history", r.unit));
    const tr = row([run, unit, status, r.readings + " of " + r.planned_readings + pct,
                    r.started_utc, r.ended_utc || "—", r.reason || ""]);
    tr.id = "run-" + r.id;
    return tr;
  });
  document.getElementById("runs").replaceChildren(
      table(["Run", "Unit", "Status", "Readings", "Started (UTC)", "Ended (UTC)", "Reason"], rows));
  set("count", runs.length + (runs.length === 1 ? " run" : " runs"));
}
render(island.data);
poll("/api/runs", render);
)JS";

constexpr const char* kRunScript = R"JS(
const svgNs = "http://www.w3.org/2000/svg";
function svg(tag, attrs, text) {
  const e = document.createElementNS(svgNs, tag);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  return e;
}
function chart(readings) {
  const box = document.getElementById("chart");
  box.replaceChildren();
  if (readings.length === 0) { box.append(el("p", "No readings yet.", "note")); return; }
  const w = 720, h = 220, left = 70, right = 10, top = 10, bottom = 30;
  const ys = readings.map(r => r.output_V * 1000);
  let lo = Math.min(...ys), hi = Math.max(...ys);
  if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
  const x = i => left + (readings.length === 1 ? 0 : i * (w - left - right) / (readings.length - 1));
  const y = v => top + (hi - v) * (h - top - bottom) / (hi - lo);
  const s = svg("svg", { width: w, height: h, viewBox: "0 0 " + w + " " + h, id: "readings-chart",
                         role: "img", "aria-label": "the last readings, mV" });
  s.append(svg("rect", { x: left, y: top, width: w - left - right, height: h - top - bottom,
                         fill: "none", stroke: "#999" }));
  s.append(svg("polyline", { points: ys.map((v, i) => x(i) + "," + y(v)).join(" "), fill: "none",
                             stroke: "#1d4ed8", "stroke-width": 1.2, class: "data" }));
  s.append(svg("text", { x: left - 5, y: top + 10, "text-anchor": "end" }, hi.toPrecision(7)));
  s.append(svg("text", { x: left - 5, y: h - bottom, "text-anchor": "end" }, lo.toPrecision(7)));
  s.append(svg("text", { x: left, y: h - 8 }, "the last " + readings.length +
               " readings, from step " + readings[0].step + " to step " + readings[readings.length - 1].step + " (output, mV)"));
  box.append(s);
}
function fits(results) {
  const box = document.getElementById("results");
  box.replaceChildren();
  box.append(el("h2", results.preliminary ? "Preliminary results: the complete tumbles so far" : "Results"));
  if (results.preliminary) {
    box.append(el("p", "Preliminary: the run is not complete; the tumbles below are fitted as they stand and change as the run goes on.", "note preliminary"));
  }
  if (results.error) { box.append(el("p", results.error, "note")); return; }
  if (results.left_out.length) box.append(el("p", "Not fitted yet: " + results.left_out.join("; "), "note"));
  const f = results.fit;
  const U = (r, k) => r.expanded_uncertainty ? r.expanded_uncertainty[k] : null;
  const rows = f.fits.map(r => {
    const delta = r.delta_o_urad !== undefined ? r.delta_o_urad : r.delta_p_urad;
    const tr = row([r.unit, String(r.run), sig(r.temperature_C, 4),
                    number(r.k1_mA_per_g, 8), number(U(r, "k1_mA_per_g"), 2),
                    number(r.k0_ug, 5), number(U(r, "k0_ug"), 2),
                    number(r.k2_ug_per_g2, 4), number(delta, 4), r.usable ? "yes" : ("no: " + r.reason)]);
    tr.className = "fit";
    tr.dataset.unit = r.unit;
    tr.dataset.run = String(r.run);
    return tr;
  });
  box.append(table(["Unit", "Run", "T (°C)", "K1 (mA/g)", "U(K1)", "K0 (µg)", "U(K0)",
                    "K2 (µg/g²)", "δ (µrad)", "Usable"], rows));
  const means = f.summaries.filter(s => s.quantity === "k1_mA_per_g" || s.quantity === "k0_ug").map(s => {
    const u = s.mean_uncertainty;
    return row([s.unit, sig(s.temperature_C, 4), s.quantity === "k1_mA_per_g" ? "K1 (mA/g)" : "K0 (µg)",
                String(s.n), number(s.mean, 8), number(s.s, 2),
                number(u ? u.expanded_uncertainty : null, 2), u ? sig(u.coverage_factor, 3) : "—"]);
  });
  if (means.length) {
    box.append(el("h3", "Mean over the runs"));
    box.append(table(["Unit", "T (°C)", "Quantity", "n", "Mean", "s", "U(mean)", "k"], means));
  }
  for (const w of f.warnings || []) box.append(el("p", "Warning: " + w, "note"));
}
function events(list) {
  const rows = list.map(e => {
    const tr = row([e.time_utc, e.kind, e.message]);
    if (["fault", "retry", "position", "storage", "interrupted"].includes(e.kind)) tr.className = "fault";
    return tr;
  });
  document.getElementById("events").replaceChildren(table(["Time (UTC)", "Kind", "Message"], rows));
}
function render(run) {
  document.title = "accelcal: run " + run.id + ", unit " + run.unit;
  set("run-id", run.id);
  set("unit", run.unit);
  const status = document.getElementById("status");
  status.textContent = run.status;
  status.className = "status status-" + run.status;
  set("plan-title", run.title || run.plan_file);
  set("station", run.station);
  set("started", run.started_utc);
  set("ended", run.ended_utc || "—");
  set("reason", run.reason || "—");
  const p = run.progress;
  const c = p.current;
  set("step", c ? "step " + c.step + " of " + p.steps_planned + ": run " + c.run + ", " + c.angle_deg +
                  "°, " + c.direction + ", " + c.mounting +
                  (c.set_point_C !== null ? ", set point " + c.set_point_C + " °C" : "")
                : p.steps_done + (p.steps_planned !== null ? " of " + p.steps_planned : "") + " steps done");
  set("readings", run.readings + " of " + run.planned_readings);
  const bar = document.getElementById("bar");
  bar.max = Math.max(1, run.planned_readings);
  bar.value = run.readings;
  set("elapsed", clock(p.elapsed_s));
  set("eta", run.status === "running" ? (p.eta_s === null ? "not known yet" : clock(p.eta_s)) : "—");
  set("faults", run.faults);
  const ch = run.chamber;
  document.getElementById("chamber-row").hidden = !ch;
  document.getElementById("chamber").hidden = !ch;
  if (ch) {
    set("chamber", ch.state + " at " + ch.set_point_C + " °C: chamber " + ch.temperature_C.toFixed(3) +
        " °C (" + (ch.distance_C >= 0 ? "+" : "") + ch.distance_C.toFixed(3) + " °C), within tolerance for " +
        clock(ch.held_s) + " of " + clock(ch.soak_s));
  }
  const ins = document.getElementById("instruments");
  ins.replaceChildren(...run.instruments.map(i => el("li", i.role + ": " + i.identity)));
  const links = document.getElementById("links");
  links.replaceChildren(link("/", "all runs"), document.createTextNode(" · "),
                        link("/units/" + encodeURIComponent(run.unit) + "/history", "history of unit " + run.unit));
  if (run.status === "complete") {
    links.append(document.createTextNode(" · "), link("/runs/" + run.id + "/report", "the report"));
  }
  chart(run.last_readings);
  fits(run.results);
  events(run.events);
}
render(island.data);
poll("/api/runs/" + island.data.id, render);
)JS";

std::string page(const std::string& title, const std::string& body, const Json& data,
                 const PageOptions& options, const char* script) {
  Json island{{"config", {{"query", options.query}, {"poll_ms", options.poll_ms}}}, {"data", data}};
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width\"><title>{}</title><style>{}</style>"
      "</head>\n<body>\n{}\n<noscript><p>This page follows the run with a script; without it, "
      "read the JSON at /api/runs.</p></noscript>\n"
      "<script type=\"application/json\" id=\"accelcal-data\">{}</script>\n<script>{}{}</script>\n"
      "</body></html>\n",
      report::xml_escape(title), kStyle, body, report::data_island(island), kCommonScript, script);
}

}  // namespace

std::string run_list_page(const Json& runs, const PageOptions& options) {
  const std::string body =
      "<header><h1>Runs</h1><p><span id=\"count\"></span> in the database. "
      "<span id=\"updated\"></span></p></header>\n<main id=\"runs\"></main>";
  return page("accelcal: runs", body, runs, options, kListScript);
}

std::string run_page(const Json& run, const PageOptions& options) {
  const std::string title = fmt::format("accelcal: run {}, unit {}", run.value("id", 0L),
                                        run.value("unit", std::string()));
  const std::string body =
      R"(<header><h1>Run <span id="run-id"></span>, unit <span id="unit"></span>
<span id="status" class="status"></span></h1>
<p><span id="plan-title"></span> · <span id="updated"></span></p><p id="links"></p></header>
<main>
<h2>Progress</h2>
<dl>
<dt>Now</dt><dd id="step"></dd>
<dt>Readings</dt><dd><span id="readings"></span> <progress id="bar" value="0" max="1"></progress></dd>
<dt>Elapsed</dt><dd id="elapsed"></dd>
<dt>Remaining (ETA)</dt><dd id="eta"></dd>
<dt id="chamber-row">Chamber</dt><dd id="chamber"></dd>
<dt>Faults and retries</dt><dd id="faults"></dd>
<dt>Station</dt><dd id="station"></dd>
<dt>Started (UTC)</dt><dd id="started"></dd>
<dt>Ended (UTC)</dt><dd id="ended"></dd>
<dt>Reason</dt><dd id="reason"></dd>
</dl>
<h2>Instruments</h2><ul id="instruments"></ul>
<h2>Last readings</h2><div id="chart"></div>
<section id="results"></section>
<h2>Events</h2><div id="events" class="events"></div>
</main>)";
  return page(title, body, run, options, kRunScript);
}

std::string message_page(int status, const std::string& title, const std::string& message) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0} {1}</title>"
      "<style>{3}</style></head>\n<body><h1>{0} {1}</h1><p>{2}</p><p><a href=\"/\">All runs</a></p>"
      "</body></html>\n",
      status, report::xml_escape(title), report::xml_escape(message), kStyle);
}

}  // namespace accelcal::live

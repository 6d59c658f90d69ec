// The certificate's page: rendered from its document alone, so that `certificate verify` can
// render it again and compare. Every member is read with at(): a document edited by hand
// throws (verify says it was changed) instead of reading past what is there.
#include <fmt/format.h>

#include <string>
#include <utility>

#include "accelcal/certificate/content.hpp"
#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/labels.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/report/page.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/report/svg_chart.hpp"
#include "basis_text.hpp"
#include "document_text.hpp"

namespace accelcal::certificate {

using detail::date_of;
using detail::kDocumentClose;
using detail::kDocumentOpen;
using detail::text_of;

namespace {

// The page's words in the document's language, and its values as the page shows them.
class Page {
 public:
  explicit Page(const Json& d) : d_(d), lang_(text_of(d.at("certificate"), "language")) {}

  const std::string& word(std::string_view key) const { return label(lang_, key); }
  std::string esc(std::string_view key) const { return report::xml_escape(word(key)); }
  const std::string& lang() const { return lang_; }
  const Json& doc() const { return d_; }

  template <class... Args>
  std::string fill(std::string_view key, Args&&... args) const {
    return fmt::format(fmt::runtime(word(key)), std::forward<Args>(args)...);
  }

 private:
  const Json& d_;
  std::string lang_;
};

void section(std::string& out, const std::string& title, const std::string& body,
             const char* cls = "") {
  out +=
      std::string("<section class=\"") + cls + "\"><h2>" + title + "</h2>" + body + "</section>\n";
}

std::string row(const std::string& label_html, const std::string& value) {
  return "<tr><th>" + label_html + "</th><td>" + report::xml_escape(value) + "</td></tr>";
}

std::string cell(const std::string& text) {
  return "<td>" + report::xml_escape(text) + "</td>";
}

// A cell whose text is not broken across lines (a date, a limit).
std::string whole(const std::string& text) {
  return "<td class=\"whole\">" + report::xml_escape(text) + "</td>";
}

// The software that evaluated the results, when the document names it (certificates issued
// before it did do not).
std::string software_sentence(const Page& p, const Json& cal) {
  const std::string software = text_of(cal, "software");
  if (software.empty()) return "";
  return " " + report::xml_escape(p.fill("software_text", fmt::arg("software", software)));
}

std::string environment_text(const Page& p) {
  const Json& e = p.doc().at("environment");
  if (e.at("temperature_min_C").is_null()) return p.word("environment_not_measured");
  return p.fill("environment_measured",
                fmt::arg("min", fmt::format("{:.1f}", e.at("temperature_min_C").get<double>())),
                fmt::arg("max", fmt::format("{:.1f}", e.at("temperature_max_C").get<double>())),
                fmt::arg("mean", fmt::format("{:.1f}", e.at("temperature_mean_C").get<double>())),
                fmt::arg("n", e.at("readings_with_temperature").get<long>()));
}

// What the results are per (certificates issued before the page said so have no basis).
std::string basis_section(const Page& p) {
  std::string body;
  for (const auto& s : detail::basis_sentences(p.lang(), p.doc().at("basis")))
    body += "<p>" + report::xml_escape(s) + "</p>";
  return body;
}

std::string set_point(const Page& p, const Json& r) {
  return r.at("temperature_C").is_null()
             ? p.word("room")
             : fmt::format("{:.1f} °C", r.at("temperature_C").get<double>());
}

std::string results_table(const Page& p) {
  std::string t = "<table class=\"results\"><thead><tr><th>" + p.esc("column_quantity") +
                  "</th><th>" + p.esc("column_set_point") + "</th><th>" + p.esc("column_runs") +
                  "</th><th>" + p.esc("column_value") + "</th><th>U</th><th>k</th><th>p</th>" +
                  "</tr></thead><tbody>";
  for (const auto& r : p.doc().at("results")) {
    const std::string unit = r.at("unit").get<std::string>();
    t += "<tr>" + cell(r.at("symbol").get<std::string>()) + cell(set_point(p, r)) +
         cell(std::to_string(r.at("runs").get<long>())) +
         cell(r.at("stated_value").get<std::string>() + " " + unit) +
         cell(r.at("stated_uncertainty").get<std::string>() + " " + unit) +
         cell(fmt::format("{:.2f}", r.at("coverage_factor").get<double>())) +
         cell(fmt::format("{:g} %", 100.0 * r.at("coverage_probability").get<double>())) + "</tr>";
  }
  return t + "</tbody></table>";
}

std::string limits_text(const Json& c, const std::string& unit) {
  if (c.at("lower").is_null()) return fmt::format("≤ {:g} {}", c.at("upper").get<double>(), unit);
  if (c.at("upper").is_null()) return fmt::format("≥ {:g} {}", c.at("lower").get<double>(), unit);
  return fmt::format("{:g} {} … {:g} {}", c.at("lower").get<double>(), unit,
                     c.at("upper").get<double>(), unit);
}

std::string percent(double p) {
  if (p > 0.999) return "> 99.9 %";
  if (p < 0.001) return "< 0.1 %";
  return fmt::format("{:.1f} %", 100.0 * p);
}

std::string conformity_section(const Page& p) {
  const std::string rule = text_of(p.doc().at("certificate"), "decision_rule");
  std::string rows;
  for (const auto& r : p.doc().at("results")) {
    const Json& c = r.at("conformity");
    if (c.is_null()) continue;
    rows +=
        "<tr>" + cell(r.at("symbol").get<std::string>()) + cell(set_point(p, r)) +
        whole(limits_text(c, r.at("unit").get<std::string>())) + "<td class=\"verdict\">" +
        p.esc("verdict_" + c.at("verdict").get<std::string>()) + "</td>" +
        cell(percent(c.at("conformance_probability").get<double>())) +
        cell(c.at("specific_risk").is_null() ? "—" : percent(c.at("specific_risk").get<double>())) +
        "</tr>";
  }
  if (rows.empty()) return "<p>" + p.esc("conformity_none") + "</p>";
  return "<p>" +
         report::xml_escape(
             p.fill("conformity_rule",
                    fmt::arg("rule", p.word(rule == "guarded" ? "rule_guarded" : "rule_simple")))) +
         "</p><table class=\"conformity\"><thead><tr><th>" + p.esc("column_quantity") +
         "</th><th>" + p.esc("column_set_point") + "</th><th>" + p.esc("column_limits") +
         "</th><th>" + p.esc("column_verdict") + "</th><th>" + p.esc("column_conformance") +
         "</th><th>" + p.esc("column_risk") + "</th></tr></thead><tbody>" + rows +
         "</tbody></table>";
}

// A role the catalogue does not name is shown as the run recorded it.
std::string role_name(const Page& p, const std::string& role) {
  const std::string* w = find_label(p.lang(), "roles." + role);
  return w != nullptr ? *w : role;
}

std::string instruments_section(const Page& p, const std::string& last_date) {
  std::string t = "<table class=\"instruments\"><thead><tr><th>" + p.esc("column_role") +
                  "</th><th>" + p.esc("column_identity") + "</th><th>" +
                  p.esc("column_certificate") + "</th><th>" + p.esc("column_calibrated_by") +
                  "</th><th>" + p.esc("column_due") + "</th></tr></thead><tbody>";
  std::string overdue;
  for (const auto& i : p.doc().at("instruments")) {
    const bool late = i.at("overdue").get<bool>();
    t += "<tr>" + cell(role_name(p, text_of(i, "role"))) + cell(text_of(i, "identity")) +
         whole(text_of(i, "certificate")) + cell(text_of(i, "calibrated_by")) +
         whole(text_of(i, "due") + (late ? " (" + p.word("overdue_mark") + ")" : "")) + "</tr>";
    if (late) {
      overdue += "<p class=\"overdue\">" +
                 report::xml_escape(
                     p.fill("overdue", fmt::arg("role", role_name(p, text_of(i, "role"))),
                            fmt::arg("identity", text_of(i, "identity")),
                            fmt::arg("due", text_of(i, "due")), fmt::arg("date", last_date))) +
                 "</p>";
    }
  }
  return t + "</tbody></table><p>" + p.esc("traceability_text") + "</p>" + overdue;
}

// The lab profile's role in the page's language, or as the profile writes it.
std::string signatory_role(const Page& p, const std::string& role) {
  const std::string* w = find_label(p.lang(), "signatories." + role);
  return w != nullptr ? *w : role;
}

std::string style(const Page& p, const std::string& number, const std::string& sha) {
  // Chinese text in a CJK font from Debian (fonts-noto-cjk), which Chromium embeds in the PDF.
  const std::string font = p.lang() == "zh" ? "\"Noto Sans CJK SC\", \"Noto Sans CJK\", sans-serif"
                                            : "\"DejaVu Sans\", sans-serif";
  // The number, the document's hash and "Page x of y" on every printed page (CSS paged media;
  // the number's characters are letters, digits and - _ . / only: NumberPattern).
  return "@page { size: A4; margin: 22mm 16mm 24mm 16mm;\n  @top-right { content: \"" +
         p.word("header_number") + " " + number + "\"; font: 9pt " + font +
         "; }\n  @bottom-left { content: \"SHA-256 " + sha +
         "\"; font: 6pt monospace; }\n  @bottom-right { content: \"" + p.word("page_before") +
         "\" counter(page) \"" + p.word("page_between") + "\" counter(pages) \"" +
         p.word("page_after") + "\"; font: 9pt " + font + "; } }\nbody { font: 10pt " + font +
         "; color: #000; }\n"
         "table { border-collapse: collapse; width: 100%; }\n"
         "th, td { border: 1px solid #999; padding: 2px 6px; text-align: left; }\n"
         // Tables break between rows, their header repeated; a heading stays with what follows
         // and the closing block (signatures, hash) is never split to a page of its own line.
         "thead { display: table-header-group; } tr { break-inside: avoid; }\n"
         "h1 { font-size: 16pt; } h2 { font-size: 11pt; margin: 10px 0 4px; break-after: avoid; }\n"
         "p { orphans: 3; widows: 3; } section.keep { break-inside: avoid; }\n"
         ".overdue { font-weight: bold; } .hash { font: 7pt monospace; } .whole { white-space: "
         "nowrap; }\n";
}

}  // namespace

std::string render_html(const Json& d) {
  const Page p(d);
  const Json& cert = d.at("certificate");
  const Json& lab = d.at("lab");
  const std::string number = text_of(cert, "number");
  const std::string sha = document_sha256(d);
  std::string out = "<!DOCTYPE html>\n<html lang=\"" + report::xml_escape(p.lang()) +
                    "\"><head><meta charset=\"utf-8\"><title>" + p.esc("title") + " " +
                    report::xml_escape(number) + "</title>\n<style>\n" + style(p, number, sha) +
                    "</style></head><body>\n<header>";
  if (!text_of(lab, "logo").empty())
    out += "<img alt=\"\" src=\"" + report::xml_escape(lab.at("logo")) + "\">";
  out += "<p><strong>" + report::xml_escape(text_of(lab, "name")) + "</strong><br>" +
         report::xml_escape(text_of(lab, "address")) + "</p>";
  if (!text_of(lab, "accreditation_body").empty()) {
    out += "<p>" +
           report::xml_escape(p.fill("accredited",
                                     fmt::arg("body", text_of(lab, "accreditation_body")),
                                     fmt::arg("number", text_of(lab, "accreditation_number")))) +
           "</p>";
  }
  out += "</header>\n<h1>" + p.esc("title") + " " + report::xml_escape(number) + "</h1>\n";
  if (!cert.at("replaces").is_null()) {
    out += "<p>" +
           report::xml_escape(
               p.fill("replaces", fmt::arg("number", cert.at("replaces").get<std::string>()))) +
           "</p>\n";
  }
  const Json& cal = d.at("calibration");
  const std::string from = date_of(text_of(cal, "from_utc"));
  const std::string to = date_of(text_of(cal, "to_utc"));
  std::string id =
      "<table>" +
      row(p.esc("date_of_issue"), date_of(text_of(cert, "issued_utc")) + p.word("utc")) +
      row(p.esc("date_of_calibration"),
          from + (to != from ? p.word("date_to") + to : std::string()) + p.word("utc"));
  if (!d.at("customer").is_null()) {
    const std::string address = text_of(d.at("customer"), "address");
    id += row(p.esc("customer"),
              text_of(d.at("customer"), "name") + (address.empty() ? "" : ", " + address));
  }
  const Json& next =
      cal.contains("next_calibration_utc") ? cal.at("next_calibration_utc") : Json(nullptr);
  if (!next.is_null()) {
    id += row(p.esc("next_calibration"), next.get<std::string>() + p.word("utc") + " (" +
                                             cal.at("next_calibration_basis").get<std::string>() +
                                             ")");
  }
  const Json& item = d.at("item");
  id += row(p.esc("item"), text_of(item, "description")) +
        row(p.esc("manufacturer"), text_of(item, "manufacturer")) +
        row(p.esc("model"), text_of(item, "model")) +
        row(p.esc("serial"), text_of(item, "serial")) + "</table>";
  section(out, p.esc("identification"), id);
  section(out, p.esc("method"),
          "<p>" +
              report::xml_escape(p.fill("method_text", fmt::arg("plan", text_of(cal, "plan")),
                                        fmt::arg("title", text_of(cal, "method")))) +
              software_sentence(p, cal) + "</p>",
          "keep");
  section(out, p.esc("environment"), "<p>" + report::xml_escape(environment_text(p)) + "</p>",
          "keep");
  if (d.contains("deviations")) {
    std::string body;
    for (const auto& text : d.at("deviations")) {
      body += "<p class=\"overdue\">" + report::xml_escape(text.get<std::string>()) + "</p>";
    }
    section(out, p.esc("deviations"), body, "keep");
  }
  section(out, p.esc("results"), results_table(p));
  if (d.contains("basis")) section(out, p.esc("basis"), basis_section(p), "keep");
  section(out, p.esc("uncertainty"), "<p>" + p.esc("uncertainty_text") + "</p>", "keep");
  section(out, p.esc("conformity"), conformity_section(p));
  section(out, p.esc("instruments"), instruments_section(p, to));
  std::string signed_by = "<table>";
  for (const auto& s : lab.at("signatories"))
    signed_by += row(report::xml_escape(signatory_role(p, text_of(s, "role"))), text_of(s, "name"));
  signed_by += "</table><p class=\"hash\">" + p.esc("hash") + " " + sha + "</p>";
  section(out, p.esc("authorisation"), signed_by, "keep");
  out +=
      std::string(kDocumentOpen) + report::data_island(d) + kDocumentClose + "\n</body></html>\n";
  return out;
}

Verification verify_html(const std::string& html) {
  Verification v;
  const auto open = html.find(kDocumentOpen);
  if (open == std::string::npos) {
    v.reason = "no embedded certificate document: this is not a certificate accelcal issued";
    return v;
  }
  const auto start = open + std::string(kDocumentOpen).size();
  const auto close = html.find(kDocumentClose, start);
  if (close == std::string::npos) {
    v.reason = "the embedded document is cut off";
    return v;
  }
  Json d;
  try {
    d = Json::parse(html.substr(start, close - start));
  } catch (const std::exception&) {
    v.reason = "the embedded document is not valid JSON: it was changed";
    return v;
  }
  if (!d.contains("certificate") || !d.at("certificate").is_object()) {
    v.reason = "the embedded document is not a certificate's";
    return v;
  }
  v.number = text_of(d.at("certificate"), "number");
  v.document_sha256 = document_sha256(d);
  v.document = d;
  std::string again;
  try {
    again = render_html(d);
  } catch (const std::exception&) {
    v.reason = "the embedded document does not make a certificate: it was changed";
    return v;
  }
  if (again != html) {
    v.reason =
        "the file differs from the certificate its embedded document makes: it was "
        "changed after issue";
    return v;
  }
  v.intact = true;
  return v;
}

}  // namespace accelcal::certificate

// The DCC of an issued certificate ([DCC312]), written from the certificate's document alone,
// so that the same document always gives the same bytes (verify_dcc writes it again).
#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/certificate/labels.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/text.hpp"
#include "dcc_parts.hpp"
#include "document_text.hpp"
#include "xml.hpp"

namespace accelcal::certificate {

namespace {

using detail::date_of;
using detail::text_of;
using namespace dcc_detail;  // NOLINT: the DCC's parts, written here

void previous_report(Element core, const Json& cert) {
  if (!cert.contains("replaces") || cert.at("replaces").is_null()) return;
  Element p = core.add("previousReport");
  words(p, "referral", "dcc_previous");
  p.add("referralID", cert.at("replaces").get<std::string>());
  p.add("procedure", "SHA-256 of the replaced certificate's page (FIPS 180-4)");
  p.add("value", text_of(cert, "replaces_sha256"));
}

void core_data(Element admin, const Json& d) {
  const Json& cert = d.at("certificate");
  const Json& cal = d.at("calibration");
  Element core = admin.add("coreData");
  core.add("countryCodeISO3166_1", text_of(d.at("lab"), "country"));
  for (const auto& lang : languages()) core.add("usedLangCodeISO639_1", lang);
  for (const auto& lang : languages()) core.add("mandatoryLangCodeISO639_1", lang);
  core.add("uniqueIdentifier", text_of(cert, "number"));
  Element id = core.add("identifications").add("identification");
  id.add("issuer", "calibrationLaboratory");
  id.add("value", fmt::format("run {}", cal.at("run_id").get<long>()));
  words(id, "name", "dcc_run");
  core.add("beginPerformanceDate", date_of(text_of(cal, "from_utc")));
  core.add("endPerformanceDate", date_of(text_of(cal, "to_utc")));
  core.add("performanceLocation", "laboratory");
  previous_report(core, cert);
}

void items(Element admin, const Json& d) {
  const Json& item = d.at("item");
  Element i = admin.add("items").add("item");
  words(i, "name", "dcc_item");
  if (!text_of(item, "description").empty())
    as_written(i, "description", text_of(item, "description"));
  const std::string maker = text_of(item, "manufacturer");
  words_by(i.add("manufacturer"), "name",
           [&](const std::string& lang) { return name_or_not_stated(lang, maker); });
  if (!text_of(item, "model").empty()) i.add("model", text_of(item, "model"));
  Element serial = i.add("identifications").add("identification");
  serial.add("issuer", "manufacturer");
  serial.add("value", text_of(item, "serial"));
  words(serial, "name", "serial");
}

void location(Element contact, const std::string& city, const std::string& country,
              const std::string& address) {
  Element l = contact.add("location");
  if (!city.empty()) l.add("city", city);
  if (!country.empty()) l.add("countryCode", country);
  if (!address.empty()) {
    as_written(l, "further", address);
  } else {
    words(l, "further", "dcc_not_stated");
  }
}

void laboratory(Element admin, const Json& d) {
  const Json& lab = d.at("lab");
  Element l = admin.add("calibrationLaboratory");
  if (!text_of(lab, "accreditation_number").empty()) {
    l.add("calibrationLaboratoryCode", text_of(lab, "accreditation_number"));
  }
  Element c = l.add("contact");
  as_written(c, "name", text_of(lab, "name"));
  c.add("eMail", text_of(lab, "email"));
  location(c, text_of(lab, "city"), text_of(lab, "country"), text_of(lab, "address"));
}

std::string signatory_role_in(const std::string& lang, const std::string& role) {
  const std::string* w = find_label(lang, "signatories." + role);
  return w != nullptr ? *w : role;
}

// The profile lists its signatories in order of signing: the last approves (mainSigner).
void resp_persons(Element admin, const Json& d) {
  Element list = admin.add("respPersons");
  const Json& signatories = d.at("lab").at("signatories");
  for (std::size_t k = 0; k < signatories.size(); ++k) {
    const std::string role = text_of(signatories[k], "role");
    Element r = list.add("respPerson");
    as_written(r.add("person"), "name", text_of(signatories[k], "name"));
    words_by(r, "description",
             [&](const std::string& lang) { return signatory_role_in(lang, role); });
    r.add("role", role);
    if (k + 1 == signatories.size()) r.add("mainSigner", "true");
  }
}

void customer(Element admin, const Json& d) {
  Element c = admin.add("customer");
  const Json& cu = d.at("customer");
  const std::string name = cu.is_null() ? std::string() : text_of(cu, "name");
  words_by(c, "name", [&](const std::string& lang) { return name_or_not_stated(lang, name); });
  c.add("eMail", "");
  location(c, "", "", cu.is_null() ? std::string() : text_of(cu, "address"));
}

Element statement(Element list, const char* ref_type) {
  Element s = list.add("statement");
  s.attribute("refType", ref_type);
  return s;
}

bool any_conformity(const Json& d) {
  for (const auto& r : d.at("results"))
    if (!r.at("conformity").is_null()) return true;
  return false;
}

void method_statements(Element list, const Json& d) {
  const Json& cal = d.at("calibration");
  Element m = statement(list, "accelcal_method");
  m.add("norm", "IEEE Std 1293-2018");
  words_by(m, "declaration", [&](const std::string& lang) {
    return fill(lang, "method_text", fmt::arg("plan", text_of(cal, "plan")),
                fmt::arg("title", text_of(cal, "method")));
  });
  Element u = statement(list, "accelcal_uncertainty");
  u.add("norm", "JCGM 100:2008");
  words(u, "declaration", "uncertainty_text");
  Element t = statement(list, "accelcal_traceability");
  t.add("traceable", "true");
  words(t, "declaration", "traceability_text");
}

void conformity_statement(Element list, const Json& d) {
  const std::string rule = text_of(d.at("certificate"), "decision_rule");
  Element c = statement(list, "accelcal_decisionRule");
  c.add("norm", "ILAC-G8:09/2019");
  if (!any_conformity(d)) {
    words(c, "declaration", "conformity_none");
    return;
  }
  words_by(c, "declaration", [&](const std::string& lang) {
    return fill(lang, "conformity_rule",
                fmt::arg("rule", label(lang, rule == "guarded" ? "rule_guarded" : "rule_simple")));
  });
}

void overdue_statements(Element list, const Json& d) {
  const std::string last = date_of(text_of(d.at("calibration"), "to_utc"));
  for (const auto& i : d.at("instruments")) {
    if (!i.at("overdue").get<bool>()) continue;
    Element s = statement(list, "accelcal_overdueInstrument");
    s.add("traceable", "false");
    words_by(s, "declaration", [&](const std::string& lang) {
      return fill(lang, "overdue", fmt::arg("role", role_in(lang, text_of(i, "role"))),
                  fmt::arg("identity", text_of(i, "identity")), fmt::arg("due", text_of(i, "due")),
                  fmt::arg("date", last));
    });
  }
}

// The recommended next calibration, with its basis as the history states it (in English).
void recalibration_statement(Element list, const Json& d) {
  const Json& cal = d.at("calibration");
  if (!cal.contains("next_calibration_utc") || cal.at("next_calibration_utc").is_null()) return;
  Element s = statement(list, "accelcal_recalibration");
  as_written(s, "declaration", text_of(cal, "next_calibration_basis"));
  s.add("date", date_of(text_of(cal, "next_calibration_utc")));
}

void accreditation_statement(Element list, const Json& d) {
  const Json& lab = d.at("lab");
  if (text_of(lab, "accreditation_body").empty()) return;
  Element s = statement(list, "accelcal_accreditation");
  words_by(s, "declaration", [&](const std::string& lang) {
    return fill(lang, "accredited", fmt::arg("body", text_of(lab, "accreditation_body")),
                fmt::arg("number", text_of(lab, "accreditation_number")));
  });
}

void statements(Element admin, const Json& d) {
  Element list = admin.add("statements");
  accreditation_statement(list, d);
  method_statements(list, d);
  conformity_statement(list, d);
  overdue_statements(list, d);
  recalibration_statement(list, d);
}

// The page as issued, carried in the DCC ([DCC312] dcc:document): the same certificate in
// both forms, and what verify_dcc checks the DCC against.
void page(Element root, const Json& d, const std::string& html) {
  Element p = root.add("document");
  words(p, "name", "dcc_page");
  p.add("fileName", text_of(d.at("certificate"), "number") + ".html");
  p.add("mimeType", "text/html");
  p.add("dataBase64", text::base64_encode(html));
}

std::string problems_text(const std::vector<xml::Problem>& problems) {
  std::string out;
  for (const auto& p : problems) out += fmt::format("\n  line {}: {}", p.line, p.message);
  return out;
}

}  // namespace

std::string dcc_detail::write(const Json& d, const std::string& html) {
  const std::string number = text_of(d.at("certificate"), "number");
  if (text_of(d.at("lab"), "country").empty()) {
    throw Error("certificate " + number +
                ": a DCC states the lab's country, and the lab profile gives none: add [lab] "
                "country = \"CN\" (its ISO 3166-1 code) to the profile and issue again");
  }
  xml::NewDocument out = xml::new_document("digitalCalibrationCertificate");
  out.root.attribute("schemaVersion", "3.1.2");
  Element admin = out.root.add("administrativeData");
  software(admin.add("dccSoftware"), d);
  core_data(admin, d);
  items(admin, d);
  laboratory(admin, d);
  resp_persons(admin, d);
  customer(admin, d);
  statements(admin, d);
  measurement_results(out.root, d);
  page(out.root, d, html);
  std::string text = xml::to_string(out.doc.get());
  // Validated as written, read back from its text (so the schema's messages carry lines).
  const xml::Doc written = xml::parse(text, number + ".xml");
  if (const auto problems = xml::validate(written.get()); !problems.empty()) {
    throw std::logic_error(
        "the DCC of certificate " + number +
        " does not validate against the DCC 3.1.2 schema:" + problems_text(problems));
  }
  return text;
}

}  // namespace accelcal::certificate

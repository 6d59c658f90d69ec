// `dcc read --json` (docs/json.md): what read_dcc found, field by field.
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/certificate/dcc.hpp"

namespace accelcal::certificate {

namespace {

using Json = nlohmann::ordered_json;

Json optional(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json or_null(const std::string& s) {
  return s.empty() ? Json(nullptr) : Json(s);
}

Json values_json(const std::vector<DccValue>& values) {
  Json out = Json::array();
  for (const auto& v : values) {
    out.push_back({{"label", or_null(v.label)},
                   {"value", v.value},
                   {"unit", v.unit},
                   {"expanded_uncertainty", optional(v.expanded_uncertainty)},
                   {"coverage_factor", optional(v.coverage_factor)},
                   {"coverage_probability", optional(v.coverage_probability)}});
  }
  return out;
}

Json items_json(const std::vector<DccItem>& items) {
  Json out = Json::array();
  for (const auto& i : items) {
    Json ids = Json::array();
    for (const auto& [name, value] : i.identifications)
      ids.push_back({{"name", name}, {"value", value}});
    out.push_back({{"name", i.name},
                   {"manufacturer", i.manufacturer},
                   {"model", or_null(i.model)},
                   {"identifications", std::move(ids)}});
  }
  return out;
}

}  // namespace

Json dcc_json(const Dcc& d) {
  Json results = Json::array();
  for (const auto& q : d.quantities) {
    results.push_back({{"result", q.result},
                       {"name", or_null(q.name)},
                       {"ref_type", or_null(q.ref_type)},
                       {"line", q.line},
                       {"text", or_null(q.text)},
                       {"values", values_json(q.values)}});
  }
  return Json{{"file", d.file},
              {"schema_version", d.schema_version},
              {"number", d.number},
              {"country", d.country},
              {"languages", d.languages},
              {"begin_date", d.begin_date},
              {"end_date", d.end_date},
              {"laboratory", d.laboratory},
              {"customer", or_null(d.customer)},
              {"software", or_null(d.software)},
              {"replaces", or_null(d.replaces)},
              {"replaces_sha256", or_null(d.replaces_sha256)},
              {"recalibration_date", or_null(d.recalibration_date)},
              {"items", items_json(d.items)},
              {"results", std::move(results)},
              {"embedded_document", or_null(d.embedded_mime_type)}};
}

}  // namespace accelcal::certificate

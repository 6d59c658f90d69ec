// The DCC 3.1.2 schema and the D-SI 2.1.0 schema it imports, compiled in (a generated header,
// src/certificate/dcc-schema/), parsed once and used for every DCC written or read.
#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <libxml/xmlschemas.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "dcc_schema_data.hpp"
#include "xml.hpp"

namespace accelcal::certificate::xml {

namespace {

// While the schema is parsed: its import of the D-SI schema is served from the library, and
// nothing else is loaded from anywhere.
xmlParserInputPtr compiled_in_only(const char* url, const char*, xmlParserCtxtPtr ctxt) {
  const std::string u = url != nullptr ? url : "";
  const std::string name = detail::kSiSchemaName;
  if (u.size() >= name.size() && u.compare(u.size() - name.size(), name.size(), name) == 0) {
    return xmlNewStringInputStream(ctxt, reinterpret_cast<const xmlChar*>(detail::kSiSchema));
  }
  return nullptr;
}

void collect(void* context, xmlErrorPtr error) {
  auto* problems = static_cast<std::vector<Problem>*>(context);
  if (error == nullptr) return;
  std::string m = error->message != nullptr ? error->message : "invalid";
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  problems->push_back(Problem{error->line, std::move(m)});
}

struct Schema {
  xmlSchemaPtr schema = nullptr;
  std::vector<Problem> problems;
};

Schema parse_schema() {
  xmlInitParser();
  Schema s;
  const xmlExternalEntityLoader previous_loader = xmlGetExternalEntityLoader();
  xmlSetExternalEntityLoader(compiled_in_only);
  xmlSchemaParserCtxtPtr ctxt = xmlSchemaNewMemParserCtxt(
      detail::kDccSchema, static_cast<int>(std::strlen(detail::kDccSchema)));
  if (ctxt != nullptr) {
    xmlSchemaSetParserStructuredErrors(ctxt, collect, &s.problems);
    s.schema = xmlSchemaParse(ctxt);
    xmlSchemaFreeParserCtxt(ctxt);
  }
  xmlSetExternalEntityLoader(previous_loader);
  return s;
}

const Schema& schema() {
  static const Schema s = parse_schema();
  return s;
}

}  // namespace

std::vector<Problem> validate(xmlDoc* doc) {
  const Schema& s = schema();
  // A schema that does not parse is a defect of the build, not of the document.
  if (s.schema == nullptr) {
    throw std::logic_error("the compiled-in DCC schema does not parse: " +
                           (s.problems.empty() ? std::string("?") : s.problems.front().message));
  }
  std::vector<Problem> problems;
  xmlSchemaValidCtxtPtr v = xmlSchemaNewValidCtxt(s.schema);
  if (v == nullptr) throw std::runtime_error("the schema validator could not be created");
  xmlSchemaSetValidStructuredErrors(v, collect, &problems);
  const int rc = xmlSchemaValidateDoc(v, doc);
  xmlSchemaFreeValidCtxt(v);
  if (rc != 0 && problems.empty()) problems.push_back(Problem{0, "the document does not validate"});
  return problems;
}

}  // namespace accelcal::certificate::xml

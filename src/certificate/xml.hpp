// The XML of the Digital Calibration Certificate (private): a thin layer over libxml2's tree for
// writing and reading elements of the DCC and D-SI namespaces, and the validation of a document
// against PTB's schemas, compiled into the library (dcc_schema.cpp).
#pragma once

#include <libxml/tree.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal::certificate::xml {

inline constexpr const char* kDccNamespace = "https://ptb.de/dcc";
inline constexpr const char* kSiNamespace = "https://ptb.de/si";

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using Doc = std::unique_ptr<xmlDoc, DocFree>;

/// An element being written: children in the DCC namespace (add) or the D-SI one (add_si),
/// text escaped by libxml2.
class Element {
 public:
  Element(xmlNodePtr node, xmlNsPtr dcc, xmlNsPtr si) : node_(node), dcc_(dcc), si_(si) {}

  Element add(const char* name, std::string_view text = {});
  Element add_si(const char* name, std::string_view text = {});
  Element& attribute(const char* name, std::string_view value);
  xmlNodePtr node() const { return node_; }

 private:
  xmlNodePtr node_;
  xmlNsPtr dcc_, si_;
};

/// A new document whose root is dcc:`root` with both namespaces declared on it.
struct NewDocument {
  Doc doc;
  Element root;
};
NewDocument new_document(const char* root);

/// The document as UTF-8 text, indented, with its XML declaration.
std::string to_string(xmlDoc* doc);

/// Where a document breaks a rule: its line (0 when not known) and libxml2's message.
struct Problem {
  int line = 0;
  std::string message;
};

/// Parses `text` without network access, DTDs or entity substitution (a DCC from another lab
/// is untrusted input). Throws accelcal::Error naming `file` and the line of the first
/// problem when it is not well-formed XML.
Doc parse(std::string_view text, const std::string& file);

/// What the DCC 3.1.2 schema (with D-SI 2.1.0) finds wrong in `doc`; empty when it is valid.
std::vector<Problem> validate(xmlDoc* doc);

// Reading.
/// The element's local name when it is in namespace `ns`, else empty.
std::string_view name_in(const xmlNode* node, const char* ns);
/// The first child element dcc:`name` (or si:`name` with `si`), or null.
const xmlNode* child(const xmlNode* parent, const char* name, bool si = false);
/// Every child element dcc:`name` (si:`name`), in order.
std::vector<const xmlNode*> children(const xmlNode* parent, const char* name, bool si = false);
/// The element's text (its descendants' text, concatenated), trimmed of surrounding spaces.
std::string text_of(const xmlNode* node);
/// An attribute's value, or empty.
std::string attribute_of(const xmlNode* node, const char* name);

}  // namespace accelcal::certificate::xml

#include "xml.hpp"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <cstring>
#include <string>

#include "accelcal/core/error.hpp"

namespace accelcal::certificate::xml {

namespace {

const xmlChar* chars(const char* s) {
  return reinterpret_cast<const xmlChar*>(s);
}

Element add_in(xmlNodePtr parent, xmlNsPtr ns, const char* name, std::string_view text,
               xmlNsPtr dcc, xmlNsPtr si) {
  const std::string content(text);
  xmlNodePtr n =
      xmlNewTextChild(parent, ns, chars(name), text.empty() ? nullptr : chars(content.c_str()));
  return Element(n, dcc, si);
}

std::string trimmed(std::string s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// The first problem libxml2 reports while parsing: its line and message.
void keep_first(void* context, xmlErrorPtr error) {
  auto* first = static_cast<Problem*>(context);
  if (error == nullptr || !first->message.empty()) return;
  first->line = error->line;
  first->message = trimmed(error->message != nullptr ? error->message : "not well-formed");
}

}  // namespace

Element Element::add(const char* name, std::string_view text) {
  return add_in(node_, dcc_, name, text, dcc_, si_);
}

Element Element::add_si(const char* name, std::string_view text) {
  return add_in(node_, si_, name, text, dcc_, si_);
}

Element& Element::attribute(const char* name, std::string_view value) {
  const std::string v(value);
  xmlNewProp(node_, chars(name), chars(v.c_str()));
  return *this;
}

NewDocument new_document(const char* root) {
  Doc doc(xmlNewDoc(chars("1.0")));
  xmlNodePtr r = xmlNewNode(nullptr, chars(root));
  xmlNsPtr dcc = xmlNewNs(r, chars(kDccNamespace), chars("dcc"));
  xmlNsPtr si = xmlNewNs(r, chars(kSiNamespace), chars("si"));
  xmlSetNs(r, dcc);
  xmlDocSetRootElement(doc.get(), r);
  return NewDocument{std::move(doc), Element(r, dcc, si)};
}

std::string to_string(xmlDoc* doc) {
  xmlChar* buffer = nullptr;
  int size = 0;
  xmlDocDumpFormatMemoryEnc(doc, &buffer, &size, "UTF-8", 1);
  std::string out(reinterpret_cast<const char*>(buffer), static_cast<std::size_t>(size));
  xmlFree(buffer);
  return out;
}

Doc parse(std::string_view text, const std::string& file) {
  xmlInitParser();
  Problem first;
  xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
  if (ctxt == nullptr) throw Error("the XML parser could not be created (out of memory)");
  xmlSetStructuredErrorFunc(&first, keep_first);
  Doc doc(xmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), file.c_str(), "UTF-8",
                            XML_PARSE_NONET));
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  const bool well_formed = ctxt->wellFormed != 0;
  xmlFreeParserCtxt(ctxt);
  if (!doc || !well_formed) {
    throw Error(
        "not well-formed XML: " +
            (first.message.empty() ? std::string("the parser stopped") : first.message),
        SourceLocation{file, static_cast<std::size_t>(first.line > 0 ? first.line : 0), 0, ""});
  }
  return doc;
}

std::string_view name_in(const xmlNode* node, const char* ns) {
  if (node == nullptr || node->type != XML_ELEMENT_NODE || node->ns == nullptr) return {};
  if (std::strcmp(reinterpret_cast<const char*>(node->ns->href), ns) != 0) return {};
  return reinterpret_cast<const char*>(node->name);
}

const xmlNode* child(const xmlNode* parent, const char* name, bool si) {
  if (parent == nullptr) return nullptr;
  for (const xmlNode* c = parent->children; c != nullptr; c = c->next) {
    if (name_in(c, si ? kSiNamespace : kDccNamespace) == name) return c;
  }
  return nullptr;
}

std::vector<const xmlNode*> children(const xmlNode* parent, const char* name, bool si) {
  std::vector<const xmlNode*> out;
  if (parent == nullptr) return out;
  for (const xmlNode* c = parent->children; c != nullptr; c = c->next) {
    if (name_in(c, si ? kSiNamespace : kDccNamespace) == name) out.push_back(c);
  }
  return out;
}

std::string text_of(const xmlNode* node) {
  if (node == nullptr) return {};
  xmlChar* t = xmlNodeGetContent(node);
  std::string out = t != nullptr ? reinterpret_cast<const char*>(t) : "";
  xmlFree(t);
  return trimmed(std::move(out));
}

std::string attribute_of(const xmlNode* node, const char* name) {
  if (node == nullptr) return {};
  xmlChar* v = xmlGetProp(node, chars(name));
  std::string out = v != nullptr ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return out;
}

}  // namespace accelcal::certificate::xml

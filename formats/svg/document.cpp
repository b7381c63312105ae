#include "formats/svg/document.hpp"

#include <algorithm>
#include <vector>

#include "formats/read_file.hpp"
#include "formats/size_limit.hpp"
#include "formats/svg/text.hpp"

namespace kerf::formats::svg {
namespace {

// libxml2 is run with XML_PARSE_HUGE (a 10^6-vertex outline is ~20 MB in one path
// attribute, past libxml2's 10 MB default), so kerf sets its own limits instead
// (docs/formats.md): the file size (kMaxSvgBytes, size_limit.hpp, checked before the file is
// read and again on its bytes), and the element nesting depth, which bounds the recursion of
// scan() and svg++'s traversal (libxml2's own HUGE depth limit is 2048).
constexpr int kMaxElementDepth = 256;

struct XmlErrors {
  std::vector<std::string> messages;
  int first_line = 0;
};

// libxml2 reports through the parser context only: nothing reaches stderr.
void collect_xml_error(void* user, xmlErrorPtr err) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(user);
  auto* errors = static_cast<XmlErrors*>(ctxt->_private);
  if (!errors || !err || err->level < XML_ERR_ERROR) return;
  if (errors->messages.empty()) errors->first_line = err->line;
  // One line per message: libxml2 puts the offending bytes of an encoding error on a second.
  std::string m = trim(err->message ? err->message : "unknown XML error");
  std::replace(m.begin(), m.end(), '\n', ' ');
  errors->messages.push_back(m);
}

struct CtxtFree {
  void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

}  // namespace

std::string read_bytes(const std::string& path) {
  return read_file_bytes(path, {"is a directory, not a file", "cannot open the file: ",
                                "cannot read the file"});
}

std::unique_ptr<xmlDoc, DocFree> parse_xml(const std::string& path, const std::string& bytes) {
  if (bytes.empty()) throw InputError(path, "", "the file is empty");
  if (bytes.size() > kMaxSvgBytes)
    throw InputError(path, "", "the file is larger than kerf's SVG limit of " +
                                   std::to_string(kMaxSvgBytes >> 20) + " MiB");
  xmlInitParser();
  std::unique_ptr<xmlParserCtxt, CtxtFree> ctxt(xmlNewParserCtxt());
  if (!ctxt) throw InputError(path, "", "cannot start the XML parser");
  XmlErrors errors;
  ctxt->_private = &errors;
  ctxt->sax->serror = collect_xml_error;
  // No network, no DTD loading, no entity substitution: a drawing needs none of them.
  const int opts = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOERROR |
                   XML_PARSE_NOWARNING | XML_PARSE_HUGE;
  std::unique_ptr<xmlDoc, DocFree> doc(xmlCtxtReadMemory(
      ctxt.get(), bytes.data(), static_cast<int>(bytes.size()), path.c_str(), nullptr, opts));
  if (!errors.messages.empty() || !doc || !ctxt->wellFormed) {
    std::string reason = "not well-formed XML: ";
    reason += errors.messages.empty() ? "the parser gave up" : errors.messages.front();
    throw InputError(path, errors.first_line > 0 ? "line " + std::to_string(errors.first_line) : "",
                     reason);
  }
  return doc;
}

// Ids for `use`, and a namespace for hand-written files that forgot xmlns.
void scan(xmlNode* node, xmlNs* adopt, Shared& shared, int depth) {
  for (; node; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    if (depth >= kMaxElementDepth)
      throw InputError(shared.file, describe(node),
                       "elements nested deeper than " + std::to_string(kMaxElementDepth));
    if (adopt && !node->ns) xmlSetNs(node, adopt);
    if (auto id = attribute(node, "id")) shared.ids.emplace(*id, node);
    if (in_svg_namespace(node) && local_name(node) == "style")
      shared.skip("<style> sheets not applied (classes that hide elements are ignored)", node);
    scan(node->children, adopt, shared, depth + 1);
  }
}

}  // namespace kerf::formats::svg

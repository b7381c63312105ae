#include "formats/svg/document.hpp"

#include <libxml/globals.h>
#include <libxml/xmlerror.h>

#include <algorithm>
#include <new>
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
  // A failed allocation (under --max-memory) can leave a truncated document that looks
  // well-formed: it is std::bad_alloc, not a message about the drawing.
  bool out_of_memory = false;
};

// libxml2 reports through the parser context only: nothing reaches stderr.
void collect_xml_error(void* user, xmlErrorPtr err) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(user);
  auto* errors = static_cast<XmlErrors*>(ctxt->_private);
  if (!errors || !err) return;
  if (err->code == XML_ERR_NO_MEMORY) errors->out_of_memory = true;
  if (err->level < XML_ERR_ERROR) return;
  if (errors->messages.empty()) errors->first_line = err->line;
  // One line per message: libxml2 puts the offending bytes of an encoding error on a second.
  std::string m = trim(err->message ? err->message : "unknown XML error");
  std::replace(m.begin(), m.end(), '\n', ' ');
  errors->messages.push_back(m);
}

// Errors raised outside the parser context (its input and text buffers failing to grow) go to
// this thread's structured handler: kept from stderr, and a failed allocation noted.
void note_buffer_error(void* user, xmlErrorPtr err) {
  if (err && err->code == XML_ERR_NO_MEMORY) static_cast<XmlErrors*>(user)->out_of_memory = true;
}

// Installs note_buffer_error for one parse and restores the handler it found.
class BufferErrors {
 public:
  explicit BufferErrors(XmlErrors& errors) : handler_(xmlStructuredError), context_(xmlStructuredErrorContext) {
    xmlSetStructuredErrorFunc(&errors, note_buffer_error);
  }
  ~BufferErrors() { xmlSetStructuredErrorFunc(context_, handler_); }
  BufferErrors(const BufferErrors&) = delete;
  BufferErrors& operator=(const BufferErrors&) = delete;

 private:
  xmlStructuredErrorFunc handler_;
  void* context_;
};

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
  std::unique_ptr<xmlDoc, DocFree> doc;
  {
    const BufferErrors watch(errors);
    doc.reset(xmlCtxtReadMemory(ctxt.get(), bytes.data(), static_cast<int>(bytes.size()), path.c_str(), nullptr,
                                opts));
  }
  if (errors.out_of_memory || ctxt->errNo == XML_ERR_NO_MEMORY) throw std::bad_alloc();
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

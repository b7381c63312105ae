// libxml2 elements as the SVG reader sees them: attribute values, names, the SVG namespace,
// and how errors and warnings name an element ("<path id="a"> at line 12", the line of its
// start tag). It does NOT parse documents (document.hpp) or interpret attributes (viewport.hpp,
// node.hpp). Private to the SVG reader.
#pragma once

#include <libxml/tree.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace kerf::formats::svg {

constexpr const char* kSvgNamespace = "http://www.w3.org/2000/svg";

// An attribute's value as text (no namespace), or nullopt when absent.
std::optional<std::string> attribute(xmlNode* node, const char* name);
// The same for an attribute in namespace `ns` (xlink:href).
std::optional<std::string> ns_attribute(xmlNode* node, const char* name, const char* ns);

std::string local_name(xmlNode* node);
bool in_svg_namespace(xmlNode* node);

// The file's text, hung on xmlDoc::_private so that describe() can find start-tag lines.
// Use: SourceText source(bytes); doc->_private = &source; while the document is read.
struct SourceText {
  const std::string* bytes = nullptr;
  std::vector<size_t> line_starts;  // offset of each line's first byte

  explicit SourceText(const std::string& b);
};

// The line of the element's start tag ("<path"), from the SourceText on its document; without
// one, the line where libxml2 saw the tag end.
long start_line(xmlNode* node);

// How errors and warnings name an element: its id if it has one, always its tag and line.
std::string describe(xmlNode* node);

}  // namespace kerf::formats::svg

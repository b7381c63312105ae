#include "formats/svg/element.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace kerf::formats::svg {

namespace {

// libxml2's copy of a value as a string, freed.
std::optional<std::string> take(xmlChar* v) {
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

// text.rfind(word, last), by memrchr for its first character: rfind compares at every byte,
// and a path's line can be megabytes long.
size_t last_at_or_before(const std::string& text, const std::string& word, size_t last) {
  if (word.empty() || word.size() > text.size()) return text.rfind(word, last);
  size_t end = std::min(last, text.size() - word.size()) + 1;  // candidates start before this
  while (end > 0) {
    const void* hit = memrchr(text.data(), word[0], end);
    if (!hit) return std::string::npos;
    const size_t at = static_cast<size_t>(static_cast<const char*>(hit) - text.data());
    if (text.compare(at, word.size(), word) == 0) return at;
    end = at;
  }
  return std::string::npos;
}

}  // namespace

std::optional<std::string> attribute(xmlNode* node, const char* name) {
  return take(xmlGetNoNsProp(node, reinterpret_cast<const xmlChar*>(name)));
}

std::optional<std::string> ns_attribute(xmlNode* node, const char* name, const char* ns) {
  return take(xmlGetNsProp(node, reinterpret_cast<const xmlChar*>(name),
                           reinterpret_cast<const xmlChar*>(ns)));
}

std::string local_name(xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

bool in_svg_namespace(xmlNode* node) {
  return node->ns && node->ns->href &&
         std::strcmp(reinterpret_cast<const char*>(node->ns->href), kSvgNamespace) == 0;
}

SourceText::SourceText(const std::string& b) : bytes(&b) {
  line_starts.push_back(0);
  const char* const begin = b.data();
  const char* const end = begin + b.size();
  for (const char* p = begin; (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p))));)
    line_starts.push_back(static_cast<size_t>(++p - begin));
}

// xmlGetLineNo gives the line where a start tag ends; Inkscape writes one attribute per line,
// so people look for the line with "<path". Attribute values cannot hold a raw '<', so the
// nearest "<name" before the end of that line is the tag's start.
long start_line(xmlNode* node) {
  const long end_line = xmlGetLineNo(node);
  const auto* src = node->doc ? static_cast<const SourceText*>(node->doc->_private) : nullptr;
  if (!src || end_line < 1 || static_cast<size_t>(end_line) > src->line_starts.size())
    return end_line;
  const std::string& text = *src->bytes;
  const size_t line_end = static_cast<size_t>(end_line) < src->line_starts.size()
                              ? src->line_starts[static_cast<size_t>(end_line)]
                              : text.size();
  std::string qname = "<";
  if (node->ns && node->ns->prefix) qname += reinterpret_cast<const char*>(node->ns->prefix) + std::string(":");
  qname += local_name(node);
  for (size_t pos = line_end; pos > 0;) {
    const size_t at = last_at_or_before(text, qname, pos - 1);
    if (at == std::string::npos) break;
    const size_t after = at + qname.size();
    if (after < text.size() && (std::isspace(static_cast<unsigned char>(text[after])) ||
                                text[after] == '/' || text[after] == '>')) {
      const auto it = std::upper_bound(src->line_starts.begin(), src->line_starts.end(), at);
      return static_cast<long>(it - src->line_starts.begin());
    }
    pos = at;
  }
  return end_line;
}

// How errors and warnings name an element: its id if it has one, always its tag and line.
std::string describe(xmlNode* node) {
  std::string s = "<";  // appended: GCC 12 warns falsely (-Wrestrict) on "<" + std::string
  s += local_name(node);
  if (auto id = attribute(node, "id")) s += " id=\"" + *id + "\"";
  return s + "> at line " + std::to_string(start_line(node));
}

}  // namespace kerf::formats::svg

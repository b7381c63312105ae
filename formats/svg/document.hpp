// The SVG file as a libxml2 document: its bytes (within kerf's size limit), parsed without
// network, DTDs or entity substitution, libxml2's errors turned into one InputError with its
// line, and one pass over the tree for the ids `use` refers to, a namespace for hand-written
// files without xmlns, <style> sheets to warn about and the nesting limit. It does NOT draw
// anything (node.hpp, traversal.hpp). Private to the SVG reader.
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <string>

#include "formats/svg/node.hpp"

namespace kerf::formats::svg {

// The whole file; InputError for a directory or a file that cannot be read.
std::string read_bytes(const std::string& path);

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};

// The document, or InputError "not well-formed XML: ..." naming the first error's line.
std::unique_ptr<xmlDoc, DocFree> parse_xml(const std::string& path, const std::string& bytes);

// Ids for `use`, and a namespace (`adopt`, when not null) for hand-written files that forgot
// xmlns; elements nested deeper than kMaxElementDepth are an InputError.
void scan(xmlNode* node, xmlNs* adopt, Shared& shared, int depth = 0);

}  // namespace kerf::formats::svg

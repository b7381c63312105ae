// svg++'s configuration for the SVG reader: which elements are drawn or descended into, which
// attributes svg++ parses for us, paths as absolute commands without shorthands, and the error
// policy (bad geometry is an InputError naming the element; what we do not draw is counted and
// ignored). All svg++ templates are instantiated in traversal.cpp alone, which also expands
// `use` (Node::load_use). It does NOT parse XML (document.hpp). Private to the SVG reader.
#pragma once

#include <libxml/tree.h>

#include <string>

#include "formats/svg/node.hpp"

namespace kerf::formats::svg {

// Walks the document from `root` (the <svg> element) with `context` as its Node. Throws
// InputError naming `path` when svg++ stops or raises its own exception.
void traverse(const std::string& path, xmlNode* root, Node& context);

}  // namespace kerf::formats::svg

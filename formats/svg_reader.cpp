// SVG reader: libxml2 parses, svg++ walks the tree, parses path data, transforms and basic
// shapes, and hands us absolute path commands; we flatten, map to mm and build the Outline.
//
// Mapping (docs/design.md, Conventions): a point (x, y) in the root <svg>'s user space becomes
// (x·s, −y·s) mm, where s is mm per user unit. It is a flip about the user-space origin with
// no page-height offset, so a drawing symmetric about y = 0 looks the same as its DXF.
// The viewBox origin and its alignment move the page, not the parts: they are not applied.
//
// s (the units rule): with a viewBox and an absolute width and/or height, s = width /
// viewBox width (or height / viewBox height). If both are given and disagree, the usual
// preserveAspectRatio rule decides: "meet" (the default) takes the smaller, "slice" the
// larger, "none" scales x and y separately (with a warning). Without a viewBox, or without an
// absolute width/height (missing, %, em, ex), one user unit is one px = 25.4/96 mm.
// Drawing::units says which rule applied.
//
// What is drawn: path, rect, circle, ellipse, polygon, polyline, line (a line is always open,
// so it is an error like any open subpath), inside svg, g, a, and use (which draws a copy of
// the element it references, shifted by x, y). Not drawn: <defs>, <symbol> (unless used),
// clipPath, mask, marker and pattern content, metadata and foreign namespaces (Inkscape's
// sodipodi:namedview). Elements with display:none (attribute or style; how Inkscape hides
// layers) are skipped with their children; visibility:hidden shapes are skipped too. Text,
// images, foreignObject and switch are skipped, and clip-path/mask attributes and <style>
// sheets ignored, each with one warning per kind and a count: the outline comes from shapes.
//
// Each subpath is a loop on its own: closed by Z, or by ending within tol.join of its start.
// A filled element (any fill but none, inherited; SVG's default is black) is a region under
// its fill-rule: its open subpaths are closed as SVG fills them, and geometry/region.hpp
// unites the regions of all elements. With fill="none" the subpaths are line art: any open
// one is an error naming the element (or, with --open-chains skip, a chain to skip). Subpaths that draw nothing (a
// trailing "m 0 0", "M x y" alone) are skipped with a warning. Curves are flattened in the
// element's own coordinates to tol.chord divided by the largest stretch of the element's
// full transform into mm, so the chord error in mm stays within tol.chord even under
// non-uniform scales and skews.
//
// The parts, under formats/svg/: document (bytes, libxml2, ids), viewport (the root's size and
// the units rule), node (the element context: svg++ events, what is drawn), emit (flattening a
// drawn element's subpaths to mm pieces), traversal (svg++'s configuration and `use`), element
// and text (naming elements and numbers in messages). This file runs them in order.
#include <libxml/tree.h>

#include <string>
#include <vector>

#include "formats/readers.hpp"
#include "formats/size_limit.hpp"
#include "formats/svg/document.hpp"
#include "formats/svg/element.hpp"
#include "formats/svg/node.hpp"
#include "formats/svg/traversal.hpp"
#include "formats/svg/viewport.hpp"

namespace kerf::formats {
namespace {

using svg::describe;
using svg::local_name;

// The root element, which must be <svg>.
xmlNode* svg_root(const std::string& path, xmlDoc* doc) {
  xmlNode* root = xmlDocGetRootElement(doc);
  if (!root) throw InputError(path, "", "the XML has no root element");
  if (local_name(root) != "svg")
    throw InputError(path, describe(root),
                     "not an SVG file: the root element is <" + local_name(root) + ">, not <svg>");
  return root;
}

// The SVG namespace for a root without xmlns (with a warning), or nullptr when it has it.
xmlNs* namespace_to_adopt(const std::string& path, xmlNode* root, Drawing& drawing) {
  if (!root->ns) {
    drawing.warnings.push_back("no SVG namespace declared (xmlns); read as SVG");
    return xmlNewNs(root, BAD_CAST svg::kSvgNamespace, nullptr);
  }
  if (!svg::in_svg_namespace(root))
    throw InputError(path, describe(root),
                     std::string("not an SVG file: <svg> is in namespace \"") +
                         reinterpret_cast<const char*>(root->ns->href) + "\"");
  return nullptr;
}

// One warning per kind of thing skipped, with a count and the first element of the kind.
std::vector<std::string> skipped_warnings(const svg::Shared& shared) {
  std::vector<std::string> skipped;
  if (shared.empty_subpaths > 0)
    skipped.push_back("skipped " + std::to_string(shared.empty_subpaths) + " empty subpath" +
                      (shared.empty_subpaths == 1 ? "" : "s") + " (a moveto with nothing drawn)");
  for (const auto& [kind, tally] : shared.skipped)
    skipped.push_back(kind + ": " + std::to_string(tally.count) + " (first: " + tally.first + ")");
  return skipped;
}

[[noreturn]] void refuse_empty(const std::string& path, xmlNode* root,
                               const std::vector<std::string>& skipped) {
  std::string reason = "the drawing has no closed outline to cut";
  for (size_t i = 0; i < skipped.size(); ++i) reason += (i == 0 ? " (" : "; ") + skipped[i];
  if (!skipped.empty()) reason += ")";
  throw InputError(path, describe(root), reason);
}

}  // namespace

Drawing read_svg(const std::string& path, const ReadOptions& options) {
  refuse_larger_than(path, kMaxSvgBytes, "SVG drawings");
  const std::string bytes = svg::read_bytes(path);
  auto doc = svg::parse_xml(path, bytes);
  const svg::SourceText source(bytes);
  doc->_private = const_cast<svg::SourceText*>(&source);
  xmlNode* root = svg_root(path, doc.get());

  svg::Shared shared;
  shared.file = path;
  shared.options = &options;
  shared.points = geometry::PointBudget(options.max_points);
  Drawing drawing;
  drawing.path = path;
  drawing.format = "svg";

  xmlNs* adopt = namespace_to_adopt(path, root, drawing);
  svg::scan(root, adopt, shared);

  shared.frame = svg::root_frame(path, root);
  if (shared.frame.viewport_w > 0 && shared.frame.viewport_h > 0)
    shared.lengths.set_viewport_size(shared.frame.viewport_w, shared.frame.viewport_h);
  drawing.units = shared.frame.units;
  drawing.mm_per_unit = shared.frame.sx;
  for (const std::string& w : shared.frame.warnings) drawing.warnings.push_back(w);

  svg::Node context(shared, root);
  svg::traverse(path, root, context);

  const std::vector<std::string> skipped = skipped_warnings(shared);
  drawing.warnings.insert(drawing.warnings.end(), skipped.begin(), skipped.end());
  if (shared.pieces.empty()) refuse_empty(path, root, skipped);
  drawing.outline = finish_outline(path, std::move(shared.pieces), options, drawing.warnings);
  return drawing;
}

}  // namespace kerf::formats

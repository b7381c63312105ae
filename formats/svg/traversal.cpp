#include "formats/svg/traversal.hpp"

#include <algorithm>
#include <type_traits>

// svg++ comes in as a SYSTEM include directory, so its own warnings are silenced already.
#include <svgpp/policy/xml/libxml2.hpp>
#include <svgpp/svgpp.hpp>

#include "formats/svg/text.hpp"

namespace kerf::formats::svg {
namespace {

// `use` references inside `use` references: like kMaxElements (node.cpp), a guard against
// chains that multiply the drawing beyond reason ("billion laughs").
constexpr int kMaxUseDepth = 32;

struct PathPolicy {
  static const bool absolute_coordinates_only = true;
  static const bool no_ortho_line_to = true;
  static const bool no_quadratic_bezier_shorthand = true;  // svg++ reflects control points
  static const bool no_cubic_bezier_shorthand = true;
  static const bool quadratic_bezier_as_cubic = false;
  static const bool arc_as_cubic_bezier = false;  // we flatten true arcs to the tolerance
};

// Containers we descend into, shapes, and elements we only count as skipped.
using ProcessedElements = boost::mpl::set<
    svgpp::tag::element::svg, svgpp::tag::element::g, svgpp::tag::element::a,
    svgpp::tag::element::use_, svgpp::tag::element::path, svgpp::tag::element::rect,
    svgpp::tag::element::circle, svgpp::tag::element::ellipse, svgpp::tag::element::polygon,
    svgpp::tag::element::polyline, svgpp::tag::element::line, svgpp::tag::element::text,
    svgpp::tag::element::image, svgpp::tag::element::foreignObject,
    svgpp::tag::element::switch_>::type;

// `use` may also reference a symbol, which is not drawn where it is defined.
using ReferencedElements =
    boost::mpl::insert<ProcessedElements, svgpp::tag::element::symbol>::type;

using ProcessedAttributes = boost::mpl::fold<
    boost::mpl::vector<svgpp::tag::attribute::transform, svgpp::tag::attribute::display,
                       svgpp::tag::attribute::visibility, svgpp::tag::attribute::clip_path,
                       svgpp::tag::attribute::mask, svgpp::tag::attribute::fill,
                       svgpp::tag::attribute::fill_rule,
                       boost::mpl::pair<svgpp::tag::element::use_, svgpp::tag::attribute::x>,
                       boost::mpl::pair<svgpp::tag::element::use_, svgpp::tag::attribute::y>>,
    svgpp::traits::shapes_attributes_by_element,
    boost::mpl::insert<boost::mpl::_1, boost::mpl::_2>>::type;

struct ContextFactories {
  template <class ParentContext, class ElementTag>
  struct apply {
    using type = svgpp::factory::context::on_stack_with_xml_element<Node>;
  };
};

struct TraversalControl {
  static bool proceed_to_element_content(const Node& n) { return n.descend(); }
  static bool proceed_to_next_child(const Node&) { return true; }
  template <class XMLElement>
  static bool process_child(const Node&, const XMLElement&) { return true; }
};

template <class AttributeTag>
std::string attribute_label(AttributeTag) {
  return svgpp::attribute_name<char>::template get<AttributeTag>();
}

// Bad geometry is an InputError naming the element; what we do not draw is ignored.
struct ErrorPolicy {
  using context_type = Node;

  template <class XMLElement, class Name>
  static bool unknown_element(const Node& n, const XMLElement& el, const Name& name) {
    n.shared().skip("unknown element <" + std::string(boost::begin(name), boost::end(name)) + ">",
                    el);
    return true;
  }

  template <class... A>
  static bool unknown_attribute(const Node&, const A&...) { return true; }

  static bool unexpected_attribute(const Node&, svgpp::detail::attribute_id,
                                   svgpp::tag::source::attribute) {
    return true;
  }

  template <class XMLElement>
  static bool unexpected_element(const Node& n, const XMLElement& el) {
    n.shared().skip("<" + local_name(el) + "> where SVG does not allow it", el);
    return true;
  }

  template <class AttributeTag>
  static bool required_attribute_not_found(const Node& n, AttributeTag tag) {
    throw n.error("required attribute \"" + attribute_label(tag) + "\" is missing");
  }

  template <class AttributeTag>
  static bool negative_value(const Node& n, AttributeTag tag) {
    throw n.error("attribute \"" + attribute_label(tag) + "\" is negative");
  }

  template <class AttributeTag, class Value>
  static bool parse_failed(const Node& n, AttributeTag tag, const Value& value) {
    const std::string v(boost::begin(value), boost::end(value));
    if (is_property<AttributeTag>()) {
      // Values we only read to skip things: an odd one must not reject a drawing.
      n.shared().skip("unrecognised " + attribute_label(tag) + " values ignored", n.xml());
      return true;
    }
    throw n.error("invalid " + attribute_label(tag) + " \"" + clip(v) + "\"");
  }

  template <class AttributeTag>
  static constexpr bool is_property() {
    return std::is_same_v<AttributeTag, svgpp::tag::attribute::display> ||
           std::is_same_v<AttributeTag, svgpp::tag::attribute::visibility> ||
           std::is_same_v<AttributeTag, svgpp::tag::attribute::clip_path> ||
           std::is_same_v<AttributeTag, svgpp::tag::attribute::mask>;
  }
};

using Traversal = svgpp::document_traversal<
    svgpp::processed_elements<ProcessedElements>,
    svgpp::processed_attributes<ProcessedAttributes>,
    svgpp::context_factories<ContextFactories>,
    svgpp::error_policy<ErrorPolicy>,
    svgpp::document_traversal_control_policy<TraversalControl>,
    svgpp::path_policy<PathPolicy>,
    svgpp::length_policy<
        svgpp::policy::length::forward_to_method<Node, const svgpp::factory::length::unitless<>>>>;
// Transform events stay at svg++'s default (the whole list joined into transform_matrix):
// svg++ takes at most 8 named parameters, one of which it adds itself.

}  // namespace

void Node::load_use() {
  auto href = ns_attribute(xml_, "href", "http://www.w3.org/1999/xlink");
  if (!href) href = attribute(xml_, "href");  // SVG 2
  const std::string ref = trim(href.value_or(""));
  if (ref.size() < 2 || ref[0] != '#') {
    shared_->skip("<use> without a local reference (#id) skipped", xml_);
    return;
  }
  auto it = shared_->ids.find(ref.substr(1));
  if (it == shared_->ids.end()) throw error("<use> refers to \"" + ref + "\", which is not in the file");
  xmlNode* target = it->second;
  for (xmlNode* up = xml_; up; up = up->parent)
    if (up == target) throw error("<use> refers to \"" + ref + "\", which contains it");
  if (std::find(shared_->use_stack.begin(), shared_->use_stack.end(), target) !=
      shared_->use_stack.end())
    throw error("<use> references form a cycle through \"" + ref + "\"");
  if (static_cast<int>(shared_->use_stack.size()) >= kMaxUseDepth)
    throw error("<use> references nest more than " + std::to_string(kMaxUseDepth) + " deep");
  ctm_ = ctm_ * Affine{1, 0, 0, 1, use_x_, use_y_};
  shared_->use_stack.push_back(target);
  Traversal::load_referenced_element<
      svgpp::referencing_element<svgpp::tag::element::use_>,
      svgpp::expected_elements<svgpp::traits::reusable_elements>,
      svgpp::processed_elements<ReferencedElements>>::load(target, *this);
  shared_->use_stack.pop_back();
}

void traverse(const std::string& path, xmlNode* root, Node& context) {
  try {
    if (!Traversal::load_document(root, context))
      throw InputError(path, describe(root), "svg++ stopped reading the document");
  } catch (const svgpp::exception_base& e) {
    // Our error policy throws InputErrors; anything else svg++ raises lands here.
    throw InputError(path, "", std::string("SVG error: ") + e.what());
  }
}

}  // namespace kerf::formats::svg

// The HTML file: the page template with its styles, script and data put inline.
#include <string_view>

#include "formats/atomic_file.hpp"
#include "view/page_assets.hpp"
#include "view/view.hpp"

namespace kerf::view {
namespace {

// Placeholders in viewer.html, each replaced once.
constexpr std::string_view kTitleMark = "<!--KERF-TITLE-->";
constexpr std::string_view kStyleMark = "/*KERF-CSS*/";
constexpr std::string_view kDataMark = "<!--KERF-DATA-->";
constexpr std::string_view kScriptMark = "/*KERF-JS*/";

void replace_once(std::string& text, std::string_view mark, const std::string& with) {
  const size_t at = text.find(mark);
  if (at != std::string::npos) text.replace(at, mark.size(), with);
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON inside <script> must never hold "</script" or "<!--": '<' appears only in strings,
// where \u003c means the same.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string base_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string render_view(const ViewInput& in) {
  std::string html = page::kHtml;
  const std::string source = in.plan.file.source_file.empty() ? "plan" : base_name(in.plan.file.source_file);
  replace_once(html, kTitleMark, html_escape("kerf view: " + source));
  replace_once(html, kStyleMark, page::kCss);
  replace_once(html, kDataMark, script_safe(view_data_json(in)));
  // The script last: it is the largest text and must not be searched for the other marks.
  replace_once(html, kScriptMark, page::kJs);
  return html;
}

void write_view(const ViewInput& in, const std::string& html_path) {
  formats::write_file_atomically(html_path, render_view(in));
}

}  // namespace kerf::view

// The viewer page's files (src/view/page), embedded at build time by embed_page.cmake into a
// generated page_assets.cpp, so the kerf binary writes pages without finding files at run time.
#pragma once

namespace kerf::view::page {

extern const char* const kHtml;  // viewer.html, with the placeholders view_html.cpp fills
extern const char* const kJs;    // viewer.js
extern const char* const kCss;   // viewer.css

}  // namespace kerf::view::page

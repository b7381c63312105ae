// Internal to kerf_exporter_report: the PDF's last pages, tables of the parts (when several),
// the sections in cutting order (the first kReportMaxSectionRows), the unreachable stretches,
// the links and the warnings, continued over pages.
#pragma once

#include <cairo.h>

#include "exporters/report_draw.hpp"

namespace kerf::exporters::detail {

// Starts a page (hooks.next_page is the caller's before it) and counts `page` on.
void draw_tables(cairo_t* cr, const ReportInput& in, const DocumentHooks& hooks, int& page);

// A white page, and its header and footer: shared with the map pages.
void page_start(cairo_t* cr);
void page_header(cairo_t* cr, const ReportInput& in, const std::string& what, int page);

}  // namespace kerf::exporters::detail

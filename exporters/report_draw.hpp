// Internal to kerf_exporter_report: the one drawing code path, onto any Cairo context.
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

#include "exporters/report.hpp"

namespace kerf::exporters::detail {

// A4 landscape, in pt: every surface gets the same page.
inline constexpr double kPageWidth = 841.89;
inline constexpr double kPageHeight = 595.28;

struct DocumentHooks {
  std::function<void()> next_page;                                  // between pages
  std::function<void(const std::string& title, int page)> bookmark;  // PDF outline, may be empty
  ReportPlacement* placement = nullptr;  // gets the overview's placement records, if set
};

// Draws the overview page; with `all_pages`, also a page per part (when there are several)
// and the tables, calling hooks.next_page between pages.
void draw_document(cairo_t* cr, const ReportInput& input, bool all_pages, const DocumentHooks& hooks);

ReportLayout layout_of_overview(const ReportInput& input);
ReportColour colour_of(char what);

}  // namespace kerf::exporters::detail

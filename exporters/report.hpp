// The plan report (docs/report.md): one drawing of a plan, made with Cairo, for a person to
// review before cutting. The same drawing code renders SVG, PDF and PNG; only the surface
// differs. The renderer reads a ReportInput, built from an in-memory Plan or from saved
// files, so `kerf report` draws exactly what `kerf plan` drew, without planning again.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "exporters/plan_json.hpp"
#include "formats/trajectory.hpp"
#include "geometry/types.hpp"
#include "planner/plan.hpp"

namespace kerf::exporters {

struct ReportLoop {
  geometry::Polyline points;  // closed, as the Outline orients it (outer CCW, holes CW)
  int part = -1;
  bool hole = false;
};

struct ReportPart {
  int outer = -1;
  std::vector<int> holes;
};

struct ReportSection {
  int id = 0;
  int loop = 0;
  char type = 'O';            // O C I S
  double s0 = 0.0, s1 = 0.0;  // arc length on the loop; s1 < s0 wraps
  double length = 0.0;
  int order = -1;             // cutting order, -1 never cut
  int direction = 0;          // +1 along the loop, -1 against, 0 not followed
  double time = 0.0;          // s spent on this section's rows (cuts, branches, reverses)
};

struct ReportLink {
  int id = 0;
  std::string kind;
  int from_section = -1, to_section = -1;
  double length = 0.0;
};

// A maximal stretch of the blade's path with one kind, section, direction and cut.
struct ReportRun {
  char kind = 'O';      // O C I S L
  int section = -1;     // -1 for links
  int direction = 1;    // +1 cutting, -1 reversing along the kerf
  int cut = 0;
  geometry::Polyline points;
};

struct ReportUnreachable {
  int loop = 0;
  double s0 = 0.0, s1 = 0.0, length = 0.0;
  geometry::Polyline points;
  std::optional<geometry::Point> pilot_hole;
  geometry::Polyline relief_cut;
  std::string reason;
};

struct ReportPilotHole {
  int loop = 0;
  geometry::Point at;
  bool used = false;
};

// The figures of the title block.
struct ReportSummary {
  std::string source_file;  // as given to kerf plan
  std::string units;        // what the reader assumed
  std::string tool;
  std::string kerf_version;
  double rmin = 0.0, feed = 0.0, kerf = 0.0;           // mm, mm/s, mm
  double cutting = 0.0, reversing = 0.0, link = 0.0;  // mm of blade travel
  double duration = 0.0;                               // s
  bool complete = true;
  std::vector<std::string> warnings;
};

struct ReportInput {
  ReportSummary summary;
  std::vector<ReportLoop> loops;
  std::vector<ReportPart> parts;
  std::vector<geometry::Polyline> closure;  // boundary of the closure, may be empty
  std::vector<ReportSection> sections;
  std::vector<ReportLink> links;
  std::vector<ReportRun> runs;  // in path order
  std::vector<ReportUnreachable> unreachable;
  std::vector<ReportPilotHole> pilot_holes;
};

// From a fresh plan and its timed trajectory (runs and section times come from the
// trajectory, as they do when reading saved files, so both give the same drawing).
ReportInput report_input(const planner::Plan& plan, const formats::Trajectory& trajectory,
                         const PlanSource& source);

// From saved files: S.plan.json and the S.traj.csv beside it (a missing trajectory gives a
// report without the path, and a warning saying so). Loop geometry comes from plan.json's
// "geometry" object; without one, `loops` is left empty and a warning is added, so the
// caller may fill the loops in (e.g. from the source drawing). Throws formats::InputError.
ReportInput read_report_input(const std::string& plan_json_path);

// Runs and per-section times from trajectory rows; fills input.runs and sections[].time.
void add_trajectory(ReportInput& input, const formats::Trajectory& trajectory);

enum class ReportFormat { Svg, Pdf, Png };

const char* extension(ReportFormat format);  // "svg", "pdf", "png"

// "svg,pdf,png" (any order, case-insensitive, spaces allowed) to formats, without repeats.
// Throws std::invalid_argument naming the bad entry.
std::vector<ReportFormat> parse_report_formats(const std::string& list);

// The whole file's bytes. SVG and PNG hold the overview page; PDF holds the overview, a page
// per part when there are several, and the table of sections.
std::string render_report(const ReportInput& input, ReportFormat format);

// Renders each format and writes STEM.svg, STEM.pdf, STEM.png atomically. Throws
// formats::WriteError (files already written stay) or std::runtime_error if Cairo fails.
void write_reports(const ReportInput& input, const std::string& stem,
                   const std::vector<ReportFormat>& formats);

// Where the drawing sits on the overview page, for tests and for tools that annotate it:
// page point (pt, y down) = (x0 + scale * x, y0 - scale * y) for a drawing point (x, y) mm.
struct ReportLayout {
  double page_width = 0.0, page_height = 0.0;  // pt
  double scale = 1.0;                          // pt per mm
  double x0 = 0.0, y0 = 0.0;
  geometry::Point to_page(geometry::Point p) const { return {x0 + scale * p.x, y0 - scale * p.y}; }
};
ReportLayout overview_layout(const ReportInput& input);

// What the overview page placed where, from the drawing code's own records (pt, y down): for
// tests that the report does not crowd. Labels are every text label and order number on the
// overview's map as drawn; none covers another, none leaves the map, and a label that finds
// no free place is left out (counted in `dropped`; the PDF's tables list everything).
struct ReportBox {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
  bool intersects(const ReportBox& o) const {
    return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
  }
  bool contains(const ReportBox& o) const {
    return o.x >= x && o.y >= y && o.x + o.w <= x + w && o.y + o.h <= y + h;
  }
};
struct ReportPlacement {
  std::vector<ReportBox> labels;
  size_t dropped = 0;
  ReportBox map;          // the overview's map area
  ReportBox legend;       // the legend as drawn
  ReportBox legend_room;  // the side panel's room for it, down to the map's bottom
};
ReportPlacement overview_placement(const ReportInput& input);

// The colour something is drawn in, as it shows on white paper (0-255 per channel): a section
// type or path kind O C I S, L link, R reverse move, U unreachable band, P pilot hole,
// X relief cut, K closure. Tests and docs use it; the paper's colours are the reference.
struct ReportColour {
  int r = 0, g = 0, b = 0;
};
ReportColour report_colour(char what);

// PNG pixels per pt (the PNG is the overview page at this zoom).
inline constexpr double kPngPixelsPerPoint = 2.0;

// The PDF's part pages and section rows stop where a person stops reading paper: a page per
// part up to kReportMaxPartPages parts (past that, the parts table lists every part), and the
// first kReportMaxSectionRows sections (plan.json lists every one). A page per part of the
// bench's 200-part sheet made a 396-page PDF, 0.48 s of its 1.1 s of CPU, and its 5600 section
// rows 150 pages more (docs/performance.md). Pinned by ReportRender.ManyPartsGetATableNotAPageEach
// and ReportRender.LongSectionListsStopAtTheirLimit.
inline constexpr size_t kReportMaxPartPages = 50;
inline constexpr size_t kReportMaxSectionRows = 1000;

// A point of a loop at arc length s from its first vertex (wrapping), and the stretch of
// the loop from s0 to s1 (s1 < s0 wraps; s1 == s0 with a length over half the loop is the
// whole loop). Both are exporters/loop_arc.hpp's, shared with kerf view.
geometry::Point point_at(const geometry::Polyline& loop, double s);
geometry::Polyline stretch(const geometry::Polyline& loop, double s0, double s1, double length);

}  // namespace kerf::exporters

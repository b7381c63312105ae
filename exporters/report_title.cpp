// The title block of the side panel (report_panel.hpp).
#include "exporters/report_panel.hpp"

namespace kerf::exporters::detail {

std::string section_counts(const ReportInput& in) {
  int n[4] = {0, 0, 0, 0};
  for (const auto& s : in.sections) {
    const size_t k = std::string("OCIS").find(s.type);
    if (k != std::string::npos) ++n[k];
  }
  return std::to_string(in.sections.size()) + " (O " + std::to_string(n[0]) + ", C " + std::to_string(n[1]) +
         ", I " + std::to_string(n[2]) + ", S " + std::to_string(n[3]) + ")";
}

double unreachable_length(const ReportInput& in) {
  double len = 0.0;
  for (const auto& u : in.unreachable) len += u.length;
  return len;
}

void title_block(Panel& p, const ReportInput& in, bool more_pages, double bottom) {
  const ReportSummary& s = in.summary;
  p.heading("Plan");
  p.row("Source", basename_of(s.source_file));
  if (!s.units.empty()) p.row("Units", s.units);
  if (!s.tool.empty()) p.row("Tool", s.tool);
  p.row("Rmin", fmt("%g mm", s.rmin));
  p.row("Feed", s.feed > 0.0 ? fmt("%g mm/s", s.feed) : "not given");
  if (s.kerf > 0.0) p.row("Kerf", fmt("%g mm", s.kerf));
  p.row("Loops", std::to_string(in.loops.size()) + " in " + std::to_string(in.parts.size()) +
                     (in.parts.size() == 1 ? " part" : " parts"));
  p.row("Sections", section_counts(in));
  // One unit for the four lengths, so they compare at a glance.
  const double total = s.cutting + s.reversing + s.link;
  auto len = [total](double mm) { return total >= 1000.0 ? fmt("%.3f m", mm / 1000.0) : fmt("%.1f mm", mm); };
  p.row("Cut", len(s.cutting));
  p.row("Reversed", len(s.reversing));
  p.row("Linked", len(s.link));
  p.row("Total travel", len(total));
  p.row("Est. time", duration_text(s.duration) + (s.feed > 0.0 ? fmt(" at %g mm/s", s.feed) : ""));
  if (s.complete) {
    p.row("Complete", "yes: every point of the curve is cut", kConvex, true);
  } else {
    const std::string n = std::to_string(in.unreachable.size());
    p.row("Complete", "NO: " + n + (in.unreachable.size() == 1 ? " stretch" : " stretches") + " (" +
                          length_text(unreachable_length(in)) + ") unreachable, in orange",
          kUnreachableText, true);
  }
  constexpr size_t kShown = 3;  // the first few: the panel is no list (the PDF's last page is)
  const std::string where = more_pages ? "on the last page" : "in the plan summary";
  auto more = [&](size_t shown) {
    return (shown == 0 ? "" : "and ") + std::to_string(s.warnings.size() - shown) + " more " + where;
  };
  size_t shown = 0;
  for (; shown < s.warnings.size() && shown < kShown; ++shown) {
    // Room for this warning, and for the line counting the rest after it.
    double need = p.row_height(s.warnings[shown]);
    if (shown + 1 < s.warnings.size()) need += p.row_height(more(shown + 1));
    if (p.y() + need > bottom) break;
    p.row(shown == 0 ? "Warnings" : "", s.warnings[shown], kReverse);
  }
  if (s.warnings.size() > shown) p.row(shown == 0 ? "Warnings" : "", more(shown), kReverse);
}

}  // namespace kerf::exporters::detail

// The report's inputs and outputs without external tools: building the input from a plan and
// from saved files, format lists, arc-length stretches, colours, and the bytes of each format.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "exporters/loop_arc.hpp"
#include "exporters/plan_json.hpp"
#include "report_support.hpp"
#include "tests/support/tolerances.hpp"

namespace kerf::test {
namespace {

using exporters::ReportFormat;

TEST(ReportFormats, ParsesListsCaseAndSpacesWithoutRepeats) {
  const auto f = exporters::parse_report_formats(" svg, PDF ,png,svg");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0], ReportFormat::Svg);
  EXPECT_EQ(f[1], ReportFormat::Pdf);
  EXPECT_EQ(f[2], ReportFormat::Png);
  EXPECT_THROW(exporters::parse_report_formats("svg,jpg"), std::invalid_argument);
  EXPECT_THROW(exporters::parse_report_formats("svg,,pdf"), std::invalid_argument);
  EXPECT_STREQ(exporters::extension(ReportFormat::Pdf), "pdf");
}

TEST(ReportStretch, FollowsTheLoopAndWrapsPastTheFirstVertex) {
  const Polyline sq{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Point p = exporters::point_at(sq, 15.0);
  EXPECT_NEAR(p.x, 10.0, kTightRelative);
  EXPECT_NEAR(p.y, 5.0, kTightRelative);
  const Point q = exporters::point_at(sq, -5.0);  // wraps backwards
  EXPECT_NEAR(q.x, 0.0, kTightRelative);
  EXPECT_NEAR(q.y, 5.0, kTightRelative);
  // 35 .. 5 wraps: (0, 5) -> (0, 0) -> (5, 0).
  const Polyline w = exporters::stretch(sq, 35.0, 5.0, 10.0);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w.front().y, 5.0, kTightRelative);
  EXPECT_EQ(w[1], (Point{0, 0}));
  EXPECT_NEAR(w.back().x, 5.0, kTightRelative);
  // Equal ends: the whole loop for a long section, nothing for a short one.
  EXPECT_NEAR(perimeter(exporters::stretch(sq, 0.0, 0.0, 40.0)), 40.0, kTightRelative);
  EXPECT_EQ(exporters::stretch(sq, 3.0, 3.0, 0.0).size(), 2u);
}

// The walk along the loop that ArcTable replaced: every query from the first vertex.
Point walked_point_at(const Polyline& loop, double s) {
  double per = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) per += geometry::distance(loop[i], loop[(i + 1) % loop.size()]);
  s = std::fmod(s, per);
  if (s < 0.0) s += per;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Point a = loop[i], b = loop[(i + 1) % loop.size()];
    const double d = geometry::distance(a, b);
    if (s <= d && d > 0.0) return a + (s / d) * (b - a);
    s -= d;
  }
  return loop.front();
}

TEST(ReportStretch, ArcTableAgreesWithAWalkAlongTheLoop) {
  // A wobbly ring with a repeated vertex (an edge of no length) and uneven edges.
  Polyline loop;
  for (int i = 0; i < 200; ++i) {
    const double a = 2.0 * M_PI * i / 200.0, r = 50.0 + 7.0 * std::sin(13.0 * a);
    loop.push_back({r * std::cos(a), r * std::sin(a)});
    if (i == 57) loop.push_back(loop.back());
  }
  const exporters::loop_arc::ArcTable<Point> arc(loop);
  const double per = arc.perimeter();
  EXPECT_NEAR(per, perimeter(loop), kTightRelative * per);
  for (int k = -50; k < 450; ++k) {
    const double s = per * k / 173.0;
    const Point want = walked_point_at(loop, s), got = arc.point_at(s);
    EXPECT_NEAR(got.x, want.x, 1e-9 * per) << s;
    EXPECT_NEAR(got.y, want.y, 1e-9 * per) << s;
    // A stretch holds every vertex it passes, in order, between its two end points.
    const Polyline st = arc.stretch(s, s + 0.3 * per, 0.3 * per);
    EXPECT_NEAR(perimeter(st) - geometry::distance(st.front(), st.back()), 0.3 * per, 1e-9 * per) << s;
  }
}

TEST(ReportColours, AreThePapersColours) {
  // Fig. 1: O black, C green, I pink, S blue, links yellow; Fig. 6: unreachable orange.
  const auto o = exporters::report_colour('O'), c = exporters::report_colour('C'), i = exporters::report_colour('I'),
             s = exporters::report_colour('S'), l = exporters::report_colour('L'), u = exporters::report_colour('U');
  EXPECT_LT(std::max({o.r, o.g, o.b}), 40);
  EXPECT_GT(c.g, c.r + 60);
  EXPECT_GT(c.g, c.b + 60);
  EXPECT_GT(i.r, 200);
  EXPECT_GT(i.b, i.g);
  EXPECT_GT(i.r, i.g + 80);
  EXPECT_GT(s.b, s.r + 80);
  EXPECT_GT(s.b, s.g + 40);
  EXPECT_GT(l.r, 200);
  EXPECT_GT(l.g, 170);
  EXPECT_LT(l.b, 80);
  EXPECT_GT(u.r, 230);
  EXPECT_GT(u.g, u.b + 40);
  EXPECT_LT(u.b, 200);
}

TEST(ReportInputFromTrajectory, SplitsRunsAtEveryChangeAndTimesSections) {
  ReportInput in = synthetic_input();
  formats::Trajectory traj;
  auto row = [&](double t, double x, int dir, int section, char kind) {
    formats::TrajectoryRow r;
    r.t = t;
    r.x = x;
    r.dir = dir;
    r.section = section;
    r.kind = kind;
    traj.rows.push_back(r);
  };
  row(0.0, 0.0, 0, 0, 'O');  // stopped at the start: belongs to what follows
  row(0.0, 0.0, 1, 0, 'O');
  row(1.0, 10.0, 1, 0, 'O');
  row(2.0, 20.0, 0, 0, 'O');
  row(2.0, 20.0, -1, 0, 'O');  // reversing
  row(3.0, 10.0, 0, 1, 'C');
  row(3.5, 10.0, 1, 1, 'C');   // a dwell, then cutting again
  row(4.5, 30.0, 1, -1, 'L');
  row(5.5, 40.0, 1, -1, 'L');
  exporters::add_trajectory(in, traj);
  ASSERT_EQ(in.runs.size(), 4u);
  EXPECT_EQ(in.runs[0].direction, 1);
  EXPECT_EQ(in.runs[0].points.size(), 3u);
  EXPECT_EQ(in.runs[1].direction, -1);
  EXPECT_EQ(in.runs[2].kind, 'C');
  EXPECT_EQ(in.runs[3].kind, 'L');
  EXPECT_EQ(in.runs[3].section, -1);
  EXPECT_NEAR(in.sections[0].time, 3.0, kTightRelative);
  EXPECT_NEAR(in.sections[1].time, 1.5, kTightRelative);  // dwell 0.5 s + 1 s cutting
}

TEST(ReportBytes, EachFormatHasItsSignatureAndTheOverviewPage) {
  const ReportInput in = synthetic_input();
  const std::string png = exporters::render_report(in, ReportFormat::Png);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  const auto layout = exporters::overview_layout(in);
  EXPECT_EQ(be32(16), static_cast<int>(std::ceil(layout.page_width * exporters::kPngPixelsPerPoint)));
  EXPECT_EQ(be32(20), static_cast<int>(std::ceil(layout.page_height * exporters::kPngPixelsPerPoint)));
  const std::string pdf = exporters::render_report(in, ReportFormat::Pdf);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  const std::string svg = exporters::render_report(in, ReportFormat::Svg);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("pt\""), std::string::npos) << "the SVG page is sized in pt";
}

TEST(ReportLayout, FitsEveryDrawingSizeOnTheSamePage) {
  // 10 mm and 10 m: the same shape lands on the same page rectangle, scaled by 1000.
  const auto small = exporters::overview_layout(synthetic_input(10.0));
  const auto large = exporters::overview_layout(synthetic_input(10000.0));
  EXPECT_NEAR(small.scale / large.scale, 1000.0, 1000.0 * kTightRelative);
  for (Point p : {Point{0, 0}, Point{100, 100}}) {
    const Point a = small.to_page(0.1 * p), b = large.to_page(100.0 * p);
    EXPECT_NEAR(a.x, b.x, 1e-6);
    EXPECT_NEAR(a.y, b.y, 1e-6);
    EXPECT_GT(a.x, 0.0);
    EXPECT_LT(a.x, small.page_width);
    EXPECT_GT(a.y, 0.0);
    EXPECT_LT(a.y, small.page_height);
  }
}

TEST(ReportSavedFiles, ReadBackWhatThePlanWrote) {
  const RealPlan real = plan_sample("keyhole.svg");
  TempDir dir("saved");
  formats::write_file_atomically(dir.file("keyhole.plan.json"), exporters::plan_json(real.plan, real.source));
  formats::write_trajectory(dir.file("keyhole.traj.csv"), real.trajectory);
  const ReportInput back = exporters::read_report_input(dir.file("keyhole.plan.json"));
  const ReportInput& mem = real.input;
  ASSERT_EQ(back.loops.size(), mem.loops.size());
  for (size_t i = 0; i < mem.loops.size(); ++i) {
    EXPECT_EQ(back.loops[i].points.size(), mem.loops[i].points.size());
    EXPECT_EQ(back.loops[i].hole, mem.loops[i].hole);
  }
  EXPECT_EQ(back.closure.size(), mem.closure.size());
  ASSERT_EQ(back.sections.size(), mem.sections.size());
  for (size_t i = 0; i < mem.sections.size(); ++i) {
    EXPECT_EQ(back.sections[i].type, mem.sections[i].type);
    EXPECT_EQ(back.sections[i].order, mem.sections[i].order);
    EXPECT_NEAR(back.sections[i].time, mem.sections[i].time, 1e-3);
  }
  EXPECT_EQ(back.runs.size(), mem.runs.size());
  EXPECT_EQ(back.unreachable.size(), mem.unreachable.size());
  EXPECT_EQ(back.summary.complete, mem.summary.complete);
  EXPECT_NEAR(back.summary.cutting, mem.summary.cutting, 1e-6 * mem.summary.cutting);
  EXPECT_EQ(back.summary.source_file, mem.summary.source_file);
  EXPECT_EQ(back.summary.warnings, mem.summary.warnings);
}

TEST(ReportSavedFiles, WithoutTheTrajectoryTheReportSaysSo) {
  const RealPlan real = plan_sample("square.svg");
  TempDir dir("notraj");
  formats::write_file_atomically(dir.file("square.plan.json"), exporters::plan_json(real.plan, real.source));
  const ReportInput back = exporters::read_report_input(dir.file("square.plan.json"));
  EXPECT_TRUE(back.runs.empty());
  ASSERT_FALSE(back.summary.warnings.empty());
  EXPECT_NE(back.summary.warnings.back().find("square.traj.csv"), std::string::npos);
  EXPECT_FALSE(exporters::render_report(back, ReportFormat::Png).empty());
}

TEST(ReportSavedFiles, BadSummariesAreInputErrorsNamingTheFile) {
  TempDir dir("bad");
  auto expect_error = [&](const std::string& text, const std::string& says) {
    const std::string path = dir.file("bad.plan.json");
    write_bytes(path, text);
    try {
      exporters::read_report_input(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const formats::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.plan.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  expect_error("{not json", "not JSON");
  expect_error("{\"format\":\"something\"}", "kerf-plan");
  expect_error("{\"format\":\"kerf-plan\",\"version\":2}", "version");
  expect_error("{\"format\":\"kerf-plan\",\"version\":1,\"parameters\":{\"rmin\":127},\"loops\":[],"
               "\"sections\":[{\"id\":0,\"loop\":0,\"type\":\"Q\",\"s0\":0,\"s1\":1,\"length\":1}]}",
               "unknown type");
  expect_error("{\"format\":\"kerf-plan\",\"version\":1,\"parameters\":{\"rmin\":127},"
               "\"loops\":[{\"part\":0,\"hole\":false}],\"geometry\":{\"loops\":[[[0,0],[1]]]},\"sections\":[]}",
               "[x, y]");
  EXPECT_THROW(exporters::read_report_input(dir.file("missing.plan.json")), formats::InputError);
}

TEST(ReportWrite, WritesEachChosenFormatBesideTheStem) {
  TempDir dir("write");
  exporters::write_reports(synthetic_input(), dir.file("s"), {ReportFormat::Svg, ReportFormat::Png});
  EXPECT_TRUE(fs::exists(dir.file("s.svg")));
  EXPECT_TRUE(fs::exists(dir.file("s.png")));
  EXPECT_FALSE(fs::exists(dir.file("s.pdf")));
  // Nothing but the outputs is left behind (no temporary files).
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir.file(""))) n += e.is_regular_file();
  EXPECT_EQ(n, 2u);
  EXPECT_THROW(exporters::write_reports(synthetic_input(), dir.file("no/such/dir/s"), {ReportFormat::Pdf}),
               formats::WriteError);
}

}  // namespace
}  // namespace kerf::test

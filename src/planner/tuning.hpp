// Every tuning constant of the section planner, named once, each with why it has its value
// and the test that fails if it is wrong. Lengths in mm, angles in radians; factors of Rmin
// or of a tolerance are plain numbers. Not here: user settings (config.hpp) and the Dubins
// solver's own numerics (dubins.cpp).
#pragma once

#include <cstddef>

namespace kerf::planner::tuning {

// Samples (sections.cpp): the automatic step is Rmin / kStepsPerRmin, so a followed arc of
// radius Rmin turns at most 1/50 rad between samples (chords stay within 0.0032 Rmin of it),
// but at least kMinSamplesPerLoop per loop and between kMinStepMm and kMaxStepMm; never
// fewer than kMinSamples samples. Pinned by: Sections.SameSectionsWhateverTheFlatteningDensity
// and the Samples golden summaries (section counts).
inline constexpr double kStepsPerRmin = 50.0;
inline constexpr double kMinSamplesPerLoop = 64.0;
inline constexpr double kMinStepMm = 0.2;
inline constexpr double kMaxStepMm = 10.0;
inline constexpr size_t kMinSamples = 8;

// Headings and curvature of samples off corners (sections.cpp) are taken over at least
// this many coverage_tol of drawing (0.25 mm by default): on an edge shorter than that, from
// the chord over that span, centred, not from the edge's own direction. Detail finer than
// the coverage tolerance is nothing the blade follows; a drawing written to 0.1 um tilts a
// 3 um edge by up to 0.03 rad (10^6 vertices on the 1 m bench blob: curvature noise near
// 1/Rmin over a sample step) but a 0.25 mm chord by about 2e-4 rad (about 1 % of 1/Rmin).
// Every sample's plan is the same as with the edges' own headings (their edges are longer,
// or their short ones sit at corners, which keep the edges' headings).
// Pinned by: Sections.DenseRoundedDrawingClassifiesAsTheSparseOne,
// Sections.SameSectionsWhateverTheFlatteningDensity, the Samples golden summaries.
inline constexpr double kHeadingSpanCoverageTols = 1.0;

// Hysteresis band on Rmin: a curvature between 1/Rmin and 1/(1.02 Rmin) keeps its
// neighbour's class, so a circle drawn at Rmin does not flicker between S and I, and a
// pass only counts where the curve is clearly tighter than the blade.
// Pinned by: Sections.SameSectionsWhateverTheFlatteningDensity, SSection.* tests.
inline constexpr double kHysteresis = 1.02;

// Branches, passes and C touches aim within this fraction of coverage_tol: coverage is
// measured at kCoverageMeasured, so the plan keeps a margin the checker can rely on.
// Pinned by: Samples.PlansPassCheckAndMatchGoldenSummaries, CSection.TouchesCoverTheArc.
inline constexpr double kCoverAim = 0.8;
// Coverage counts a point cut within this fraction of coverage_tol: slightly stricter than
// the promise, so the independent checker (which measures at coverage_tol) agrees.
// Pinned by: RandomShapes.PlanPassesIndependentCheck, Coverage.*.
inline constexpr double kCoverageMeasured = 0.9;

// Closure: a sample is on the closure when its 2*Rmin disc is free within this fraction of
// the disc (plus 2 waste_tol): every path that relies on the disc is checked against the
// waste on its own, and polygons drawn for circles need that slack.
// Pinned by: Sections.LoosePlateIsAllOutside, Samples golden summaries (circle_r120.svg).
inline constexpr double kDiscSlack = 0.01;
// Closure: a disc sliding between two on-closure runs may shrink by this fraction of its
// radius and still count as joining them (the straight slide cuts corners a rolling disc
// would not). Pinned by: Samples golden summaries (plate_holes.dxf, keyhole.svg).
inline constexpr double kSlideDiscShrink = 0.125;

// S branches: origins farther than this many Rmin from the target cannot give a short
// branch. Pinned by: PaperCardioid.* (the cusp is reached from far out).
inline constexpr double kBranchReachRmin = 3.0;
// S branches: at most this many tangent arcs (shortest first) are tried per target point;
// longer arcs are never chosen by cut-per-mm. Pinned by: Samples golden summaries.
inline constexpr size_t kMaxArcCandidates = 96;
// S branches: once this many arcs proved feasible, further single arcs are skipped (the
// waste test is the cost). Pinned by: Samples golden summaries.
inline constexpr size_t kMaxFeasibleArcs = 24;
// S passes: only the shortest few Dubins approaches are tested against the waste; a pass
// whose short approaches all cross material is a pilot hole's job.
// Pinned by: PaperCardioid.*, SSection.PassCutsAStretch.
inline constexpr size_t kMaxPassApproaches = 8;
// S branches: a stop and a reversal cost as much as this much travel (mm) on top of
// 2 * coverage_tol, so many tiny branches lose to one longer one. Pinned by: PaperCardioid.*.
inline constexpr double kStopCostMm = 10.0;
// S branches: a pass is a candidate for a point when its tangent point lies within this
// many half-widths of the stretch it clears. Pinned by: PaperCardioid.*.
inline constexpr double kPassWindowHalfWidths = 1.5;
// S branches: tangent points of passes are tried this many Rmin either side of a target,
// and tails extend this many Rmin towards the middle of their chain, so a cusp can be
// reached from far out; a dead end cut first begins at most this far before its junction
// (turn_round.cpp: the cardioid's turns round 0.3 rad of t out, about 150 mm).
// Pinned by: PaperCardioid.*, Cardioid.SamePlanHoweverItIsDrawn.
inline constexpr double kPassSearchRmin = 2.0;
// Poses along a branch at which sub-branches may leave (mm); the same spacing plans and
// cuts, so positions agree. Pinned by: PaperCardioid.*.
inline constexpr double kBranchPoseStep = 2.0;
// Longest chord when a branch or path is sampled for waste and coverage tests (mm).
// Pinned by: RandomShapes.PlanPassesIndependentCheck.
inline constexpr double kPathSampleStep = 5.0;

// C touches: a straight touch is at most this many sample steps long either side, so a
// touch never spans a bend the samples would show. Pinned by: CSection.TouchesCoverTheArc.
inline constexpr double kTouchHalfSteps = 3.0;

// Links may first back up along fresh kerf by at most this many Rmin: beyond that a
// reversal is longer than any loop in waste. The same for the turn-round estimates
// (turn_round.cpp), which also try lead starts that far apart. Pinned by: Samples golden
// summaries, Cardioid.SamePlanHoweverItIsDrawn.
inline constexpr double kMaxBackUpRmin = 4.0;
// ... trying a back-up point every Rmin / this (mm). Pinned by: Samples golden summaries.
inline constexpr double kBackUpStridesPerRmin = 16.0;

// Connect (paper Algorithm 2): the mirror point of a 2 Rmin reorientation disc lies this
// many Rmin from the pose. Geometry, not tuning; named so it is written once.
inline constexpr double kMirrorRmin = 4.0;
// Connect search: at most this many via points, nearest first. Pinned by:
// RandomShapes.PlanPassesIndependentCheck (links that need a via).
inline constexpr size_t kMaxVias = 16;
// Connect search: via points are the disc centres of about this many samples of each loop.
inline constexpr size_t kViaPointsPerLoop = 32;
// Connect search: headings tried at each via point (evenly spaced).
inline constexpr int kViaHeadings = 8;

// Pilot holes inside holes: headings tried for the blade going in (evenly spaced), first
// with single links, then this coarser set with the full link search.
// Pinned by: Samples golden summaries (plate_holes.dxf).
inline constexpr int kPilotHeadings = 16;
inline constexpr int kPilotHeadingsFull = 4;

// --pilot-holes auto (pilot_cover.cpp), all pinned by Samples.SquareInSquareCompleteFromPilotHoles
// and RandomShapes.PlanPassesIndependentCheck (its pilot-hole leg):
// at most this many holes: a drawing that needs more wants a smaller Rmin, not a sieve;
inline constexpr size_t kMaxHoles = 64;
// a hole must cut at least this much new curve (mm), or this fraction of what is left of
// its stretch (a short stretch is finished by one hole, however little it is);
inline constexpr double kMinGainMm = 1.0;
inline constexpr double kMinGainOfStretch = 0.9;
// drilling and putting the blade in costs as much as this many Rmin of travel;
inline constexpr double kDrillCostRmin = 2.0;
// the shortest this-many approaches from candidate holes are tested against the waste;
inline constexpr size_t kMaxPilotApproaches = 12;
// at most this many samples of one uncut stretch are tried as targets.
inline constexpr size_t kPilotSamplesPerStretch = 40;

// Remedies for unreachable stretches (unreachable.cpp): a pilot hole is looked for up to
// this many Rmin from the stretch, at Rmin / kRemedyStepsPerRmin (at least 1 mm) apart, in a
// fan of +-kRemedyFanSteps steps of kRemedyFanStep rad about the normal (+-80 degrees).
// Pinned by: Samples.PlansPassCheckAndMatchGoldenSummaries (square_in_square.svg proposals)
// and Samples.SquareInSquareCompleteFromPilotHoles.
inline constexpr double kRemedyReachRmin = 6.0;
inline constexpr double kRemedyStepsPerRmin = 50.0;
inline constexpr int kRemedyFanSteps = 8;
inline constexpr double kRemedyFanStep = 3.14159265358979323846 / 18.0;

// Depth probes (depth_grid.hpp): the cell sizes of the lazily filled grids, coarsest first.
// A probe is decided by the first level whose cell centre's depth, plus or minus the
// distance to it, leaves out the threshold; else it gets an exact nearest-edge query.
// Speed only: every answer is the exact one, whatever the sizes.
// Pinned by: WasteMap.GridBoundsHoldTheExactDepth (bounds hold, most probes decided), and
// the byte-identical plans of docs/performance.md (bench drawings, samples).
inline constexpr double kDepthCellsMm[] = {16.0, 4.0, 1.0};
// Depth memo (depth_grid.hpp): 2^this many exact depths kept by point, enough for the ends
// of a link's candidates and a remedy's start. Speed only: a stored value is the exact one.
// Pinned by: WasteMap.ProbesAnswerAsOneQueryPerPoint, the byte-identical plans as above.
inline constexpr int kDepthMemoBits = 12;

// Coverage (coverage.hpp): the path's segments are filed in square cells this many times the
// coverage tolerance wide. Wider cells hold more segments to test per sample, narrower ones
// file each segment in more cells; speed only, a sample the grid cannot decide within rounding
// goes to the nearest-segment query.
// Pinned by: Coverage.GridAnswersAsThePointSegmentDistances, the byte-identical plans as above.
inline constexpr double kCoverageCellsPerTol = 16.0;

// Edge index (edge_index.hpp): the WasteMap's hierarchy of edge boxes ends in leaves of at
// most this many edges. Bigger leaves test more edges per query, smaller ones add levels;
// speed only, every query answers as the full search (the same projection and predicate).
// Pinned by: EdgeIndex.AnswersAsTheSegmentTree, the byte-identical plans of
// docs/performance.md (bench drawings, samples).
inline constexpr unsigned kEdgeIndexLeafSize = 4;
// Chord runs (waste_map.cpp, polyline_in_waste and path_in_waste's fine test): near the
// boundary, where a point's clearance disc holds no chord, at most this many chords are
// tested one by one from ends known to be in waste before the clearance is asked for again
// (to catch a path that has moved into open waste). Speed only: every chord passes the same
// segment test or lies in a clearance disc, whatever the count.
// Pinned by: WasteMap.PathTestAnswersAsTestingEveryChord,
// WasteMap.PolylineAlongTheBoundaryAnswersAsTestingEveryChord, the byte-identical plans.
inline constexpr int kChordsWithoutDisc = 8;

// --- Link search speed (noisy blob) ---
// Leg memo (leg_memo.hpp): 2^this many pairs of poses whose waste-free word the link search
// has looked for. A failed link is tried again from the same blade pose within a few hundred
// leg searches (the bench's noisy blob: every repeat within 374), so 8192 slots keep them.
// Speed only: a stored answer is the one a fresh search gives.
// Pinned by: Connect.LegMemoAnswersAsSearchingAfresh, the byte-identical plans of
// docs/performance.md (bench drawings, samples).
inline constexpr int kLegMemoBits = 13;
// Chord runs (waste_map.cpp): the clearance disc at a chord's start comes from the depth
// grid when a cell's bound shows a disc this many times the chord's length (so that it holds
// a few chords); else from the exact depth. Speed only: every disc is waste, and a chord in
// one passes the segment test, whatever its radius.
// Pinned by: WasteMap.PathTestAnswersAsTestingEveryChord,
// WasteMap.LongPathTestAnswersAsTestingEveryChord, the byte-identical plans.
inline constexpr double kDiscChords = 1.0;
// Path tests (waste_map.cpp, path_in_waste): after the coarse probes, the chords of a path's
// last this many mm are tested before the rest. Links that pass the probes and fail mostly
// graze the curve just before the touch they arrive at (the noisy blob: 28 000 of 50 000
// within 20 mm of the end); 8 mm was faster there than 20 or 40. Speed only: every chord is
// tested once, and the answer is whether all of them pass, in whatever order.
// Pinned by: WasteMap.PathTestWithItsTailFirstAnswersAsTestingEveryChord, the byte-identical plans.
inline constexpr double kTailFirstMm = 8.0;
// Link words turned away by their end segments (primitive_reach.hpp): a segment that holds a
// point deeper in material than this many waste_tol leaves the waste. A path that
// path_in_waste passes is at most 1.5 tol deep (its chords at most tol, within tol/2 of the
// arcs); 2 keeps a margin of tol/2 over that, far above the points' rounding.
// Pinned by: PrimitiveReach.TurnsAwayOnlyWordsThatLeaveTheWaste, the byte-identical plans.
inline constexpr double kReachDepthTols = 2.0;
// The primitives are sampled at kReachFirstMm, then every kReachStepMm (or farther, where the
// depth shows no deep point can be nearer), up to kReachSpanMm from the pose. Speed only: the
// words worth turning away enter the material within a few mm of the pose, and sampling
// farther costs more depth probes than it saves path tests. Instructions of `kerf plan
// --formats json` (callgrind) against none turned away: noisy 10^5 3348 M -> 1940 M, wavy
// (Rmin 20) 2017 M -> 2027 M; a first sample at 3 mm gave noisy 2106 M, a 16 mm span wavy
// 2104 M (1 mm steps), a 4 mm span noisy 2189 M.
// Pinned by: PrimitiveReach.TurnsAwayOnlyWordsThatLeaveTheWaste, the byte-identical plans.
inline constexpr double kReachFirstMm = 1.0;
inline constexpr double kReachStepMm = 3.0;
inline constexpr double kReachSpanMm = 12.0;

}  // namespace kerf::planner::tuning

// Every tolerance the tests compare with, in one place, with the reason for its size.
#pragma once

namespace kerf::test {

// Lengths of flattened curves fall short of the true length by O(chord^2 / R) per chord;
// at the default 0.01 mm chord tolerance that is far below 0.05 % of any sample's length.
inline constexpr double kLengthRelative = 5e-4;
// Areas lose at most about (2/3) * chord tolerance * perimeter.
inline constexpr double kAreaRelative = 5e-4;
// Bounding boxes move by at most the chord tolerance (0.01 mm) plus rounding in the file.
inline constexpr double kBBoxMm = 0.02;
// Exact arithmetic or round-trips through text with 9+ significant digits.
inline constexpr double kTightRelative = 1e-9;
// Dubins paths are closed-form: end-pose error relative to max(rho, |coordinates|), heading
// error in radians; rounding stays near 1e-15 and the deliberate snaps at most 1e-10.
inline constexpr double kDubinsEndpointRelative = 1e-9;
// Dubins lengths from two closed-form implementations, relative to max(rho, length).
inline constexpr double kDubinsLengthRelative = 1e-9;
// assimp stores mesh vertices as 32-bit floats (24-bit mantissa): a coordinate below 512 mm
// is off by at most 1.5e-5 mm, so the samples' areas and lengths move by well under 1e-6.
inline constexpr double kMeshFloatRelative = 1e-6;
// ... and bounding boxes by at most 3e-5 mm (a float's spacing just below 512 mm).
inline constexpr double kMeshFloatMm = 1e-4;

// Chords at the default 0.01 mm tolerance cut inside curves: area falls short by at most
// (2/3) x 0.01 mm x perimeter, more than kAreaRelative on curves below ~30 mm radius.
inline constexpr double kChordAreaPerLength = 0.0067;

// Round offset corners are polygons circumscribing their arcs within the chord tolerance c;
// their perimeter exceeds the arc's by about (4 pi / 3) c per full turn: allow 5 c.
inline constexpr double kRoundCornerPerimeterPerChord = 5.0;

// Report pixels (0-255 per channel): anti-aliased edges blend a line with what is under it,
// and poppler and Cairo rasterise a little differently; a line's centre is within a few
// levels of its colour, so 40 separates the report's colours from each other and from white.
inline constexpr int kReportColourLevels = 40;
// Report pixels: section bands are 2.8 pt wide and paths 1 pt on top of them; looking within
// 2 pt of a section's centre line finds the band even where a path or arrowhead covers it.
inline constexpr double kReportSearchPt = 2.0;
// Report line widths are fixed in pt: the same band drawn at two drawing scales differs only by
// how anti-aliasing falls on the pixel grid, at most a pixel.
inline constexpr int kReportWidthPixels = 1;

// G-code words carry 4 decimals: a written point is within 0.5e-4 x sqrt 2 = 7.1e-5 mm of
// the path's own; matching a program point to its trajectory row allows that twice.
inline constexpr double kGcodeRoundingMm = 2e-4;
// Moves lie within the exporter's 0.01 mm arc tolerance of the path the rows interpolate,
// plus the rounding of end points and of I J (at most 1.5e-4 mm together).
inline constexpr double kGcodeArcMm = 0.0102;
// C carries 4 decimals of a degree (5e-5); it is the trajectory's own heading.
inline constexpr double kGcodeDegrees = 1e-3;
// A move's time from its length and F (3 decimals of mm/min) against the rows' time: the
// rounding of F and of the end points is well under a millisecond for any move.
inline constexpr double kGcodeTimeSeconds = 1e-3;

}  // namespace kerf::test

namespace kerf::test {
// Golden plan lengths: the planner is deterministic; 1 % leaves room for floating-point
// differences between compilers without hiding a changed plan.
inline constexpr double kGoldenLengthRelative = 0.01;
// A plan may come out shorter than its golden summary, never longer: 0.1 % is room for
// rounding between compilers, well under what any change of a branch or link moves.
inline constexpr double kGoldenNoLongerRelative = 1e-3;
// A pilot hole's centre keeps its radius from the part, less the 0.02 mm a path may graze it
// (the planner's waste tolerance).
inline constexpr double kPilotHoleClearanceMm = 0.02;
}  // namespace kerf::test

namespace kerf::test {
// kerf-sim integrates each 1 ms step along the exact arc, so a pose stays on its circle up
// to rounding: a few ulps of the coordinates per step, 16 eps per step is generous.
inline constexpr double kSimArcRoundingPerStep = 16 * 2.220446049250313e-16;
// The truth log prints wheel speeds with 3 decimals (half a unit of the last: 5e-4 mm/s).
inline constexpr double kSimTruthSpeedMmS = 5e-4;
// ... and poses with 4 decimals for x and y (mm) and 6 for theta (rad).
inline constexpr double kSimTruthXyMm = 5e-5;
}  // namespace kerf::test

// The file writers of shapes.hpp: the generated drawings as SVG, DXF and binary STL, the
// inputs of the reader benchmarks. Written with stdio for speed: a 10^6-vertex drawing is
// tens of MB.
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "tests/bench/shapes.hpp"
#include "geometry/ring.hpp"

namespace kerf::bench {
namespace {

using geometry::Point;

struct FileClose {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileClose>;

File open(const std::string& path) {
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  return f;
}

void finish(File f, const std::string& path) {
  if (std::ferror(f.get()) || std::fclose(f.release()) != 0)
    throw std::runtime_error("cannot write " + path);
}

geometry::BBox bounds(const std::vector<geometry::SourceLoop>& loops) {
  geometry::BBox box;
  for (const auto& l : loops) box.add(geometry::bounding_box(l.points));
  return box;
}

void put_float(std::FILE* f, float v) { std::fwrite(&v, sizeof v, 1, f); }

void put_triangle(std::FILE* f, const float (&v)[9]) {
  for (int i = 0; i < 3; ++i) put_float(f, 0.0f);  // normal: readers recompute it
  for (const float c : v) put_float(f, c);
  const std::uint16_t attributes = 0;
  std::fwrite(&attributes, sizeof attributes, 1, f);
}

}  // namespace

void write_svg(const std::vector<geometry::SourceLoop>& loops, const std::string& path) {
  const geometry::BBox box = bounds(loops);
  const double w = box.xmax - box.xmin + 20, h = box.ymax - box.ymin + 20;
  File f = open(path);
  // User units are mm; kerf's y flip maps user y to -y mm, so write -y to keep the drawing.
  std::fprintf(f.get(),
               "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.3fmm\" "
               "height=\"%.3fmm\" viewBox=\"%.3f %.3f %.3f %.3f\">\n",
               w, h, box.xmin - 10, -box.ymax - 10, w, h);
  // Line art (fill="none"), not filled paths: each loop is its own <path>, and filled ones
  // would paint the holes over, so kerf would read the sheet's parts without their holes.
  // As line art the loops' nesting decides what is a hole, as in the in-memory shapes.
  for (const auto& l : loops) {
    std::fputs("<path fill=\"none\" stroke=\"black\" d=\"M", f.get());
    for (const Point& p : l.points) std::fprintf(f.get(), " %.4f %.4f", p.x, -p.y);
    std::fputs(" Z\"/>\n", f.get());
  }
  std::fputs("</svg>\n", f.get());
  finish(std::move(f), path);
}

void write_dxf(const std::vector<geometry::SourceLoop>& loops, const std::string& path) {
  File f = open(path);
  std::fputs("0\nSECTION\n2\nENTITIES\n", f.get());
  for (const auto& l : loops) {
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point a = l.points[i], b = l.points[(i + 1) % n];
      std::fprintf(f.get(), "0\nLINE\n8\n0\n10\n%.6f\n20\n%.6f\n30\n0.0\n11\n%.6f\n21\n%.6f\n31\n0.0\n",
                   a.x, a.y, b.x, b.y);
    }
  }
  std::fputs("0\nENDSEC\n0\nEOF\n", f.get());
  finish(std::move(f), path);
}

void write_stl(const std::vector<geometry::SourceLoop>& loops, const std::string& path) {
  const auto& ring = loops.front().points;
  const std::size_t n = ring.size();
  constexpr float kTop = 10.0f;
  File f = open(path);
  char header[80] = "kerf bench: an extruded loop";
  std::fwrite(header, 1, sizeof header, f.get());
  const auto triangles = static_cast<std::uint32_t>(4 * n);
  std::fwrite(&triangles, sizeof triangles, 1, f.get());
  for (std::size_t i = 0; i < n; ++i) {
    const auto ax = static_cast<float>(ring[i].x), ay = static_cast<float>(ring[i].y);
    const auto bx = static_cast<float>(ring[(i + 1) % n].x), by = static_cast<float>(ring[(i + 1) % n].y);
    put_triangle(f.get(), {ax, ay, 0, bx, by, 0, bx, by, kTop});     // side wall, outward
    put_triangle(f.get(), {ax, ay, 0, bx, by, kTop, ax, ay, kTop});
    put_triangle(f.get(), {0, 0, kTop, ax, ay, kTop, bx, by, kTop});  // top, facing +z
    put_triangle(f.get(), {0, 0, 0, bx, by, 0, ax, ay, 0});           // bottom, facing -z
  }
  finish(std::move(f), path);
}

}  // namespace kerf::bench

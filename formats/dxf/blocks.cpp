// INSERT: a block drawn at a placement (position, rotation, scale, column and row array),
// recursively, with the layer rule for entities on layer "0" (builder.hpp). Refuses undefined
// and external blocks, blocks that insert themselves, nesting past kMaxBlockDepth and
// drawings that expand past kMaxInserts block references.
#include <algorithm>

#include "formats/dxf/builder.hpp"
#include "formats/dxf/values.hpp"

namespace kerf::formats::dxf {
namespace {

constexpr int kMaxBlockDepth = 64;
// Limits that keep a small hostile file from expanding into gigabytes.
constexpr size_t kMaxInserts = 1'000'000;

// The innermost kMaxListed blocks of a nesting, then "...", so that a message about an entity
// 64 blocks deep stays one readable line (tests/bad/dxf/block_nesting_10000_deep.dxf).
std::string innermost_blocks(const std::string& via) {
  static const std::string kStep = ", in block ";
  size_t at = 0;
  for (size_t i = 0; i < kMaxListed; ++i) {
    at = via.find(kStep, at + 1);
    if (at == std::string::npos) return via;
  }
  return via.substr(0, at) + ", in ...";
}

}  // namespace

void Builder::insert(size_t id, const std::string& layer, const Context& ctx) {
  const auto* ins = std::get_if<InsertE>(&data_[id]);
  if (!ins) fail(id, layer, ctx, "INSERT without a block name");
  const auto blk = scan_.blocks.find(upper(ins->name));
  if (blk == scan_.blocks.end())
    fail(id, layer, ctx, "block " + quote(ins->name) + " is not defined");
  const auto* def = std::get_if<BlockE>(&data_[blk->second.record]);
  const Point base = def ? def->base : Point{};
  if (def && (def->flags & 4))
    fail(id, layer, ctx, "block " + quote(ins->name) + " is an external reference (xref)");
  if (std::find(stack_.begin(), stack_.end(), blk->first) != stack_.end()) {
    std::string path;
    for (const std::string& k : stack_) path += k + " -> ";
    fail(id, layer, ctx, "block " + quote(ins->name) + " inserts itself (" + path + blk->first + ")");
  }
  if (ctx.depth >= kMaxBlockDepth)
    fail(id, layer, ctx, "blocks nested deeper than " + std::to_string(kMaxBlockDepth));
  if (ins->sx == 0 || ins->sy == 0) fail(id, layer, ctx, "scale factor is zero");
  const int cols = std::max(ins->cols, 1), rows = std::max(ins->rows, 1);
  inserts_ += static_cast<size_t>(cols) * static_cast<size_t>(rows);
  if (inserts_ > kMaxInserts)
    fail(id, layer, ctx, "the drawing expands to more than " + std::to_string(kMaxInserts) +
                             " block references");
  const auto o = ocs(ins->ext);
  if (!o) {
    note(tilted_, "INSERT", id);
    return;
  }
  stack_.push_back(blk->first);
  const Affine place = ctx.m.after(*o).after(Affine::translate(ins->at))
                           .after(Affine::rotate(ins->angle * kPi / 180));
  const Affine local = Affine::scale(ins->sx, ins->sy).after(Affine::translate(-1.0 * base));
  for (int cc = 0; cc < cols; ++cc)
    for (int rr = 0; rr < rows; ++rr) {
      Context child;
      child.m = place.after(Affine::translate({cc * ins->col_sp, rr * ins->row_sp})).after(local);
      child.layer = layer;
      child.via = innermost_blocks(", in block " + ins->name + " (" + describe(rec(id)) + ")" + ctx.via);
      child.depth = ctx.depth + 1;
      walk(blk->second.entities, child, false);
    }
  stack_.pop_back();
}

}  // namespace kerf::formats::dxf

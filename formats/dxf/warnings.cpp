// The DXF reader's warnings: one line per kind of entity skipped (with the handles or lines of
// the first kMaxListed), the layer filter's and hidden layers' counts, and the summaries
// read_dxf gives when nothing is left to cut.
#include <algorithm>

#include "formats/dxf/builder.hpp"
#include "formats/dxf/values.hpp"

namespace kerf::formats::dxf {
std::string Builder::degenerate_summary() const {
  std::string s;
  for (const auto& [t, ids] : degenerate_) s += (s.empty() ? "" : "; ") + t + " " + list(ids);
  return s;
}

std::string Builder::skipped_summary() const {
  std::string s;
  for (const auto& [t, ids] : unsupported_)
    s += (s.empty() ? "" : ", ") + std::to_string(ids.size()) + " " + t;
  return s;
}

std::string Builder::list(const std::set<size_t>& ids) const {
  const bool all_handles =
      std::all_of(ids.begin(), ids.end(), [&](size_t id) { return !rec(id).handle.empty(); });
  std::string s = !all_handles ? "" : ids.size() == 1 ? "handle " : "handles ";
  size_t i = 0;
  for (auto it = ids.begin(); it != ids.end() && i < kMaxListed; ++it, ++i) {
    const Record& r = rec(*it);
    if (i) s += ", ";
    if (all_handles) s += r.handle;
    else s += r.handle.empty() ? "line " + std::to_string(r.line) : "handle " + r.handle;
  }
  if (ids.size() > kMaxListed) s += " and " + std::to_string(ids.size() - kMaxListed) + " more";
  return s;
}

void Builder::summarize(const Bag& bag, const std::string& verb,
                        const std::string& why) {
  for (const auto& [key, ids] : bag) {
    drawing_.warnings.push_back(verb + " " + std::to_string(ids.size()) + " " + key +
                                (ids.size() == 1 ? " entity" : " entities") + " (" +
                                list(ids) + ")" + why);
  }
}

// "N entities on A (n), B (m)": a bag of entities by layer.
std::string Builder::per_layer(const Bag& bag, const std::string& on) {
  size_t n = 0;
  std::string layers;
  for (const auto& [l, ids] : bag) {
    n += ids.size();
    layers += (layers.empty() ? "" : ", ") + l + " (" + std::to_string(ids.size()) + ")";
  }
  return std::to_string(n) + " entities " + on + " " + layers;
}

void Builder::report() {
  summarize(unsupported_, "skipped", ": not cuttable geometry");
  summarize(paper_, "skipped", ": only model space is read");
  summarize(tilted_, "skipped", ": not parallel to the XY plane");
  summarize(degenerate_, "skipped", ": zero length or fewer than two vertices");
  summarize(flattened3d_, "read", " onto the XY plane, dropping z");
  summarize(fitted_, "interpolated", ": the cubic through the fit points as CAD programs draw it (no control points)");
  if (!filtered_.empty())
    drawing_.warnings.push_back("layer filter skipped " + per_layer(filtered_));
  if (!hidden_.empty())
    drawing_.warnings.push_back("skipped " + per_layer(hidden_, "on frozen or off layers:") +
                                "; name a layer with --layer to cut it");
  for (const std::string& l : opt_.layers)
    if (!kept_layers_.count(upper(l)))
      drawing_.warnings.push_back("layer filter: no entities on layer " + l);
}

}  // namespace kerf::formats::dxf

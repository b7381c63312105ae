// Label placement by least hidden ink (report_ink.hpp).
#include "exporters/report_ink.hpp"

namespace kerf::exporters::detail {

Point best_spot(const InkGrid& grid, const std::vector<Point>& candidates, double w, double h) {
  Point best = candidates.front();
  double best_cost = 1e300;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double c = grid.cost(around(candidates[i], w, h)) * 10.0 + static_cast<double>(i);
    if (c < best_cost) {
      best_cost = c;
      best = candidates[i];
    }
  }
  return best;
}

}  // namespace kerf::exporters::detail

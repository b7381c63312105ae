#include "geometry/point_budget.hpp"

#include <string>

namespace kerf::geometry {

PointLimitError::PointLimitError(size_t limit)
    : std::runtime_error("the drawing flattens to more than " + std::to_string(limit) +
                         " points at this chord tolerance (kerf's limit)"),
      limit_(limit) {}

void PointBudget::take(double n) {
  if (!fits(n)) throw PointLimitError(limit_);
  used_ += static_cast<size_t>(n);
}

}  // namespace kerf::geometry

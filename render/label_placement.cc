#include "render/label_placement.h"

#include <algorithm>
#include <cmath>

namespace sliderlab::render {

std::optional<TextBox> place_box(double width, double height, double preferred_x,
                                 double preferred_y, const TextBox& bounds,
                                 const std::vector<TextBox>& obstacles, double gap) {
  if (width > bounds.x1 - bounds.x0 || height > bounds.y1 - bounds.y0) return std::nullopt;
  std::vector<double> xs{preferred_x};
  std::vector<double> ys{preferred_y};
  for (const TextBox& o : obstacles) {
    xs.insert(xs.end(), {o.x1 + gap, o.x0 - gap - width});
    ys.insert(ys.end(), {o.y1 + gap, o.y0 - gap - height});
  }
  for (double& x : xs) x = std::clamp(x, bounds.x0, bounds.x1 - width);
  for (double& y : ys) y = std::clamp(y, bounds.y0, bounds.y1 - height);
  std::optional<TextBox> best;
  double best_cost = INFINITY;
  for (const double y : ys)
    for (const double x : xs) {
      const double cost = std::abs(x - preferred_x) + 2 * std::abs(y - preferred_y);
      if (cost >= best_cost) continue;
      const TextBox box{x, y, x + width, y + height};
      const TextBox padded{x - gap, y - gap, x + width + gap, y + height + gap};
      if (std::none_of(obstacles.begin(), obstacles.end(),
                       [&](const TextBox& o) { return padded.intersects(o); })) {
        best = box;
        best_cost = cost;
      }
    }
  return best;
}

}  // namespace sliderlab::render

#include "parkstack/core/path.hpp"

namespace parkstack::core {

double Path::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += distance(points[i - 1].pose, points[i].pose);
  return total;
}

int Path::cusp_count() const {
  int cusps = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].direction != points[i - 1].direction) ++cusps;
  return cusps;
}

std::vector<Pose> Path::poses() const {
  std::vector<Pose> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.pose);
  return out;
}

}  // namespace parkstack::core

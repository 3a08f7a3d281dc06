#include "parkstack/planner/y_index.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace parkstack::planner {

YBucketIndex::YBucketIndex(double y_min, double y_max, double iy_step_m) : y_min_(y_min), step_(iy_step_m) {
  assert(iy_step_m > 0.0 && y_max > y_min);
  // IYSIZE (Algorithm 2, line 1).
  buckets_.resize(static_cast<std::size_t>(std::floor((y_max - y_min) / iy_step_m)) + 1);
}

void YBucketIndex::add(std::int32_t id, const Eigen::Vector2d& position, double heading_rad) {
  // Each list is kept sorted by x so that radius queries scan only their x-range.
  auto& bucket = buckets_[static_cast<std::size_t>(bucket_of(position.y()))];
  const auto at = std::upper_bound(bucket.begin(), bucket.end(), position.x(),
                                   [](double x, const Entry& e) { return x < e.position.x(); });
  bucket.insert(at, {id, position, heading_rad});
  ++size_;
}

std::int32_t YBucketIndex::nearest(const Eigen::Vector2d& query) const {
  const int iy = bucket_of(query.y());
  const int last = static_cast<int>(buckets_.size()) - 1;
  std::int32_t best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Entry& e) {
    const double d2 = (e.position - query).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && e.id < best)) {
      best_d2 = d2;
      best = e.id;
    }
  };
  // A bucket is sorted by x: it is scanned from the query's x outwards, each way
  // until the gap in x alone exceeds the best distance (its square is at most the
  // entry's squared distance, to the bit), so the answer is the whole bucket's.
  const auto scan = [&](int b) {
    const auto& bucket = buckets_[static_cast<std::size_t>(b)];
    const auto mid = std::lower_bound(bucket.begin(), bucket.end(), query.x(),
                                      [](const Entry& e, double x) { return e.position.x() < x; });
    for (auto it = mid; it != bucket.end(); ++it) {
      const double dx = it->position.x() - query.x();
      if (dx * dx > best_d2) break;
      consider(*it);
    }
    for (auto it = mid; it != bucket.begin();) {
      --it;
      const double dx = it->position.x() - query.x();
      if (dx * dx > best_d2) break;
      consider(*it);
    }
  };
  // The paper widens while c_min > as * IYSTEP, testing before ring `as` is
  // searched; but a node one ring further out can be as close as
  // (as - 1) * IYSTEP. We test after the ring: once rings 0..as are searched,
  // every other node is more than as * IYSTEP away in y alone, so the answer is exact.
  for (int as = 0;; ++as) {
    const int lo = iy - as, hi = iy + as;
    if (lo < 0 && hi > last) break;  // every bucket searched
    if (lo >= 0) scan(lo);
    if (hi <= last && hi != lo) scan(hi);
    const double reach = as * step_;
    if (best >= 0 && best_d2 <= reach * reach) break;
  }
  return best;
}

void YBucketIndex::within(const Eigen::Vector2d& query, double radius_m, std::vector<std::int32_t>& out) const {
  first_within(query, radius_m, [&](std::int32_t id) {
    out.push_back(id);
    return false;  // take every one
  });
}

}  // namespace parkstack::planner

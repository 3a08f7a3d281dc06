#pragma once
// The y-bucketed nearest-neighbour index of the paper's Algorithm 2: nodes are
// kept in lists by floor(y / IYSTEP); a query searches its bucket, then rings
// of buckets further out, while a closer node could still lie beyond them.
// Each entry keeps its node's heading too, so that a radius query can leave
// nodes out by heading and position without reading them (the Accelerated
// RRT*'s NearNodes).
#include <algorithm>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace parkstack::planner {

class YBucketIndex {
 public:
  /// Buckets cover [y_min, y_max]; points outside are clamped to the end buckets.
  YBucketIndex(double y_min, double y_max, double iy_step_m);

  /// AddIY (Algorithm 2, lines 5-8).
  void add(std::int32_t id, const Eigen::Vector2d& position, double heading_rad = 0.0);
  /// NearestNeighbor (Algorithm 2, lines 11-24): the id with the least
  /// Euclidean distance, or -1 when empty; ties go to the smallest id.
  std::int32_t nearest(const Eigen::Vector2d& query) const;
  /// Every id within radius_m (Euclidean) of the query, appended to out in no fixed order.
  void within(const Eigen::Vector2d& query, double radius_m, std::vector<std::int32_t>& out) const;
  /// The same, leaving out each id whose position p and heading h (as added) have keep(p, h) false.
  template <class Keep>
  void within(const Eigen::Vector2d& query, double radius_m, Keep&& keep, std::vector<std::int32_t>& out) const;
  /// The first id within radius_m, in within()'s order, that `accept` takes; -1 when none does.
  template <class Accept>
  std::int32_t first_within(const Eigen::Vector2d& query, double radius_m, Accept&& accept) const;

  std::size_t size() const { return size_; }

 private:
  struct Entry {
    std::int32_t id;
    Eigen::Vector2d position;
    double heading_rad;
  };
  // floor((y - y_min) / IYSTEP), clamped to the buckets. Inline: every query asks it
  // twice or more. Clamped before the cast, which then truncates a value >= 0 as floor
  // would: the same bucket, without floor's call.
  int bucket_of(double y) const {
    return static_cast<int>(std::clamp((y - y_min_) / step_, 0.0, static_cast<double>(buckets_.size() - 1)));
  }
  /// Calls stop(entry) on each entry within radius_m, in within()'s order, until it returns true.
  template <class Stop>
  const Entry* scan_within(const Eigen::Vector2d& query, double radius_m, Stop&& stop) const;

  double y_min_, step_;
  std::vector<std::vector<Entry>> buckets_;
  std::size_t size_ = 0;
};

template <class Stop>
const YBucketIndex::Entry* YBucketIndex::scan_within(const Eigen::Vector2d& query, double radius_m, Stop&& stop) const {
  // Each bucket the ball meets, from its x-range only (the buckets are sorted by x).
  const double r2 = radius_m * radius_m;
  const int lo = bucket_of(query.y() - radius_m), hi = bucket_of(query.y() + radius_m);
  for (int b = lo; b <= hi; ++b) {
    const auto& bucket = buckets_[static_cast<std::size_t>(b)];
    auto it = std::lower_bound(bucket.begin(), bucket.end(), query.x() - radius_m,
                               [](const Entry& e, double x) { return e.position.x() < x; });
    for (; it != bucket.end() && it->position.x() <= query.x() + radius_m; ++it)
      if ((it->position - query).squaredNorm() <= r2 && stop(*it)) return &*it;
  }
  return nullptr;
}

template <class Accept>
std::int32_t YBucketIndex::first_within(const Eigen::Vector2d& query, double radius_m, Accept&& accept) const {
  const Entry* e = scan_within(query, radius_m, [&](const Entry& entry) { return accept(entry.id); });
  return e ? e->id : -1;
}

template <class Keep>
void YBucketIndex::within(const Eigen::Vector2d& query, double radius_m, Keep&& keep,
                          std::vector<std::int32_t>& out) const {
  scan_within(query, radius_m, [&](const Entry& e) {
    if (keep(e.position, e.heading_rad)) out.push_back(e.id);
    return false;  // every one
  });
}

}  // namespace parkstack::planner

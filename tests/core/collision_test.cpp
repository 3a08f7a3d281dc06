// Hand-made cases of the exact footprint check.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "parkstack/core/collision.hpp"

using namespace parkstack::core;
using V = Eigen::Vector2d;

namespace {
// A 4 x 2 m car whose rear axle is 1 m from its rear: footprint x in [-1, 3], y in [-1, 1].
CarParams box_car() {
  CarParams c;
  c.length = 4.0;
  c.width = 2.0;
  c.wheelbase = 2.0;
  c.rear_overhang = 1.0;
  c.min_turning_radius = 5.0;
  return c;
}
const Bounds kWide{-100, 100, -100, 100};

bool hits(const Obstacles& o, const Pose& p, const CarParams& car = box_car()) {
  return CollisionChecker(car, kWide, o).collides(p);
}
}  // namespace

TEST(Footprint, CornersFollowThePose) {
  const auto c = footprint_corners(box_car(), {1.0, 2.0, std::numbers::pi / 2});
  EXPECT_NEAR(c[0].x(), 2.0, 1e-12);  // rear-right: 1 m behind (down), 1 m right (+x)
  EXPECT_NEAR(c[0].y(), 1.0, 1e-12);
  EXPECT_NEAR(c[2].x(), 0.0, 1e-12);  // front-left
  EXPECT_NEAR(c[2].y(), 5.0, 1e-12);
  EXPECT_NEAR(max_corner_radius(box_car()), std::hypot(3.0, 1.0), 1e-12);
  EXPECT_NEAR(box_car().max_steer_rad(), std::atan(2.0 / 5.0), 1e-12);
}

TEST(CircleCollision, TouchingCountsOverlapCountsApartIsFree) {
  Obstacles o;
  o.circles.push_back({V(4.0, 0.0), 1.0});  // touches the front bumper at x = 3
  EXPECT_TRUE(hits(o, {0, 0, 0}));
  o.circles[0].center = V(4.0 + 1e-9, 0.0);
  EXPECT_FALSE(hits(o, {0, 0, 0}));
  o.circles[0].center = V(1.0, 0.5);  // inside the footprint entirely
  o.circles[0].radius = 0.1;
  EXPECT_TRUE(hits(o, {0, 0, 0}));
  o.circles[0] = {V(0.0, 0.0), 10.0};  // contains the footprint
  EXPECT_TRUE(hits(o, {0, 0, 0}));
}

TEST(CircleCollision, StraddlingACornerOfARotatedBox) {
  Obstacles o;
  const Pose p{0, 0, std::numbers::pi / 4};
  const V corner = footprint_corners(box_car(), p)[2];  // front-left corner
  const V outward = (corner - V(0, 0)).normalized();
  o.circles.push_back({corner + 0.3 * outward, 0.31});
  EXPECT_TRUE(hits(o, p));
  o.circles[0].radius = 0.29;
  EXPECT_FALSE(hits(o, p));
}

TEST(SegmentCollision, CrossingTouchingInsideAndApart) {
  Obstacles o;
  o.segments.push_back({V(-5, 1.0), V(5, 1.0)});  // along the left side: touching
  EXPECT_TRUE(hits(o, {0, 0, 0}));
  o.segments[0] = {V(-5, 1.001), V(5, 1.001)};
  EXPECT_FALSE(hits(o, {0, 0, 0}));
  o.segments[0] = {V(0.2, 0.2), V(0.3, 0.3)};  // wholly inside
  EXPECT_TRUE(hits(o, {0, 0, 0}));
  o.segments[0] = {V(2.9, -5), V(3.1, 5)};  // crosses the front
  EXPECT_TRUE(hits(o, {0, 0, 0}));
  // Rotated by 30 degrees the front-right corner moves: a wall at x = 3 is now clear of it.
  o.segments[0] = {V(3.2, -5), V(3.2, 5)};
  EXPECT_FALSE(hits(o, {0, 0, std::numbers::pi / 6}));
  EXPECT_TRUE(hits(o, {0.5, 0, std::numbers::pi / 6}));  // front-right corner at x = 3.1 + 0.5
}

TEST(PolygonCollision, ContainmentBothWaysAndConcaveNotch) {
  Obstacles o;
  o.polygons.push_back({{V(-10, -10), V(10, -10), V(10, 10), V(-10, 10)}});  // car inside it
  EXPECT_TRUE(hits(o, {0, 0, 0.3}));
  o.polygons[0] = {{V(0, -0.2), V(0.5, -0.2), V(0.5, 0.2), V(0, 0.2)}};  // inside the car
  EXPECT_TRUE(hits(o, {0, 0, 0.3}));
  // A U-shaped garage, open at the bottom; the car parked in the notch is free.
  o.polygons[0] = {{V(-2, -2), V(-1.1, -2), V(-1.1, 4), V(1.1, 4), V(1.1, -2), V(2, -2), V(2, 5), V(-2, 5)}};
  EXPECT_FALSE(hits(o, {0, 0, std::numbers::pi / 2}));
  EXPECT_TRUE(hits(o, {0, 1.05, std::numbers::pi / 2}));  // front bumper at y = 4.05
  EXPECT_TRUE(hits(o, {0.15, 0, std::numbers::pi / 2}));  // side touches x = 1.1 plus
}

TEST(BoundsCollision, OutsideOrOnTheBoundsCollides) {
  const Obstacles none;
  const Bounds b{-5, 5, -5, 5};
  const CollisionChecker checker(box_car(), b, none);
  EXPECT_FALSE(checker.collides({0, 0, 0}));
  EXPECT_TRUE(checker.collides({2.0, 0, 0}));   // front at x = 5: on the bound
  EXPECT_TRUE(checker.collides({10.0, 0, 0}));  // wholly outside
}

TEST(SafetyMargin, InflatesEverySide) {
  CarParams car = box_car();
  car.safety_margin = 0.2;
  Obstacles o;
  o.segments.push_back({V(-5, 1.15), V(5, 1.15)});
  EXPECT_TRUE(hits(o, {0, 0, 0}, car));
  EXPECT_FALSE(hits(o, {0, 0, 0}));
}

TEST(Clearance, DistanceToTheNearestObstacle) {
  Obstacles o;
  o.circles.push_back({V(5.0, 0.0), 1.0});           // 1 m ahead of the bumper
  o.segments.push_back({V(-5, 3.0), V(5, 3.0)});     // 2 m left
  o.polygons.push_back({{V(-4, -4), V(-2, -4), V(-2, -2), V(-4, -2)}});  // corner (-2,-2) vs (-1,-1)
  const CollisionChecker checker(box_car(), kWide, o);
  EXPECT_NEAR(checker.clearance({0, 0, 0}), 1.0, 1e-12);
  o.circles.clear();
  EXPECT_NEAR(CollisionChecker(box_car(), kWide, o).clearance({0, 0, 0}), std::sqrt(2.0), 1e-12);
  EXPECT_EQ(CollisionChecker(box_car(), kWide, Obstacles{}).clearance({0, 0, 0}), std::numeric_limits<double>::infinity());
  o.polygons[0] = {{V(-10, -10), V(10, -10), V(10, 10), V(-10, 10)}};
  EXPECT_EQ(CollisionChecker(box_car(), kWide, o).clearance({0, 0, 0}), 0.0);
}

TEST(SweptCheck, CatchesAThinWallBetweenSparsePoses) {
  Obstacles o;
  o.segments.push_back({V(10, -5), V(10, 5)});
  const CollisionChecker checker(box_car(), kWide, o);
  const std::vector<Pose> path{{0, 0, 0}, {20, 0, 0}};  // both ends free, the wall between
  EXPECT_FALSE(checker.collides(path[0]));
  EXPECT_FALSE(checker.collides(path[1]));
  EXPECT_TRUE(checker.path_collides(path));
  const std::vector<Pose> short_path{{0, 0, 0}, {5, 0, 0}};
  EXPECT_FALSE(checker.path_collides(short_path));
}

TEST(SweptCheck, RotationInPlaceSweepsTheCorners) {
  Obstacles o;
  o.circles.push_back({V(0.0, 3.0), 0.05});  // the front sweeps through (0, 3) when turning by 90 degrees
  const CollisionChecker checker(box_car(), kWide, o);
  EXPECT_FALSE(checker.collides({0, 0, 0}));
  EXPECT_FALSE(checker.collides({0, 0, std::numbers::pi}));
  EXPECT_TRUE(checker.motion_collides({0, 0, 0}, {0, 0, std::numbers::pi / 2 + 0.3}));
}

// box_collides: the footprint's own box answers as collides; a box that holds the
// footprint touches whatever the footprint touches, and more (a post just past
// its front, a wall it is wholly inside).
TEST(BoxCollision, TheFootprintsBoxIsCollidesAndABiggerBoxTouchesMore) {
  const CarParams car = box_car();
  Obstacles o;
  o.circles = {{{3.5, 0.0}, 0.2}};  // 0.3 m ahead of the front at the origin
  o.segments = {{{-5.0, 1.4}, {5.0, 1.4}}};  // 0.4 m left of the left side
  const CollisionChecker checker(car, kWide, o);
  const FootprintBox f = footprint_box(car);
  const V lo{f.x_min, f.y_min}, hi{f.x_max, f.y_max};
  for (const Pose& p : {Pose{0, 0, 0}, Pose{0.35, 0, 0}, Pose{0, 0.45, 0}, Pose{0.2, 0.3, 0.1}, Pose{-3, -2, 2.0}})
    EXPECT_EQ(checker.box_collides(p, std::cos(p.heading), std::sin(p.heading), lo, hi), checker.collides(p))
        << p.x << ", " << p.y;
  EXPECT_FALSE(checker.collides({0, 0, 0}));
  EXPECT_TRUE(checker.box_collides({0, 0, 0}, 1.0, 0.0, lo, hi + V{0.35, 0.0}));  // reaches the post
  EXPECT_TRUE(checker.box_collides({0, 0, 0}, 1.0, 0.0, lo, hi + V{0.0, 0.45}));  // reaches the wall
  EXPECT_FALSE(checker.box_collides({0, 0, 0}, 1.0, 0.0, lo - V{0.1, 0.1}, hi + V{0.25, 0.35}));
  // Turned a quarter: the box's x axis is the world's y.
  EXPECT_TRUE(checker.box_collides({0, -3, std::numbers::pi / 2}, 0.0, 1.0, lo, hi + V{1.5, 0.0}));
  // A box wholly inside a polygon collides, as the footprint would.
  Obstacles yard;
  yard.polygons = {{{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}}}};
  EXPECT_TRUE(CollisionChecker(car, kWide, yard).box_collides({0, 0, 0}, 1.0, 0.0, lo, hi));
  // Past the bounds: as the footprint.
  EXPECT_TRUE(CollisionChecker(car, {-2, 4, -2, 2}, {}).box_collides({0, 0, 0}, 1.0, 0.0, lo, hi + V{1.5, 0.0}));
}

// Box2D 2.4.1 facts this relies on (docs/architecture.md): static and kinematic bodies make
// no contacts, so overlap is tested with b2TestOverlap on QueryAABB candidates
// and clearance measured with b2Distance. Polygons and edges get a zero skin
// (b2_polygonRadius would make every shape 1 cm fatter); circles keep their
// radius, which b2Distance honours with useRadii.
#include "parkstack/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "parkstack/core/geometry.hpp"

namespace parkstack::sim {

namespace {
b2Vec2 to_b2(const Eigen::Vector2d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

// Clearance beyond this is not searched for shape by shape first.
constexpr float kNearQueryMargin = 3.0f;
}  // namespace

struct World::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;
  b2Body* car = nullptr;
  b2PolygonShape car_shape;
  std::vector<b2Body*> agents;  // one per scenario agent, its index in the body's user data
  b2AABB everything{};

  explicit Impl(const core::Scenario& s) {
    b2BodyDef ground_def;
    ground = world.CreateBody(&ground_def);
    auto add = [&](b2Shape& shape) {
      b2FixtureDef f;
      f.shape = &shape;
      b2Fixture* fixture = ground->CreateFixture(&f);
      // The fixture holds a clone, and b2ChainShape::Clone resets the skin.
      if (shape.GetType() != b2Shape::e_circle) fixture->GetShape()->m_radius = 0.0f;
    };
    for (const auto& c : s.obstacles.circles) {
      b2CircleShape shape;
      shape.m_p = to_b2(c.center);
      shape.m_radius = static_cast<float>(c.radius);
      add(shape);
    }
    for (const auto& seg : s.obstacles.segments) {
      b2EdgeShape shape;
      shape.SetTwoSided(to_b2(seg.a), to_b2(seg.b));
      shape.m_radius = 0.0f;
      add(shape);
    }
    for (const auto& poly : s.obstacles.polygons) {
      // The outline as a loop finds every crossing; triangles fill the inside,
      // so a footprint wholly inside a non-convex polygon overlaps too.
      std::vector<b2Vec2> loop;
      for (const auto& p : poly.points)
        if (loop.empty() || b2DistanceSquared(loop.back(), to_b2(p)) > 4.0f * b2_linearSlop * b2_linearSlop)
          loop.push_back(to_b2(p));
      while (loop.size() > 1 && b2DistanceSquared(loop.back(), loop.front()) <= 4.0f * b2_linearSlop * b2_linearSlop)
        loop.pop_back();
      b2ChainShape chain;
      chain.CreateLoop(loop.data(), static_cast<int32>(loop.size()));
      chain.m_radius = 0.0f;
      add(chain);
      for (const auto& tri : core::triangulate(poly.points)) {
        // Debian's Box2D keeps its asserts: a sliver (tiny area or a near-zero
        // edge) would abort in b2PolygonShape::Set. The outline still covers it.
        const double area = 0.5 * std::abs(core::cross(tri[1] - tri[0], tri[2] - tri[0]));
        const double shortest = std::min({(tri[1] - tri[0]).norm(), (tri[2] - tri[1]).norm(), (tri[0] - tri[2]).norm()});
        if (area < 1e-4 || shortest < 4.0 * b2_linearSlop) continue;
        const b2Vec2 v[3] = {to_b2(tri[0]), to_b2(tri[1]), to_b2(tri[2])};
        b2PolygonShape shape;
        shape.Set(v, 3);
        shape.m_radius = 0.0f;
        add(shape);
      }
    }
    b2BodyDef car_def;
    car_def.type = b2_kinematicBody;
    car = world.CreateBody(&car_def);
    // Contact is physical: the margin is the planner's.
    const core::FootprintBox b = core::footprint_box(core::without_margin(s.car));
    const b2Vec2 corners[4] = {{static_cast<float>(b.x_min), static_cast<float>(b.y_min)},
                               {static_cast<float>(b.x_max), static_cast<float>(b.y_min)},
                               {static_cast<float>(b.x_max), static_cast<float>(b.y_max)},
                               {static_cast<float>(b.x_min), static_cast<float>(b.y_max)}};
    car_shape.Set(corners, 4);
    car_shape.m_radius = 0.0f;
    b2FixtureDef f;
    f.shape = &car_shape;
    car->CreateFixture(&f);
    for (std::size_t i = 0; i < s.agents.size(); ++i) add_agent(s.agents[i], i);
    everything.lowerBound = {-1e7f, -1e7f};
    everything.upperBound = {1e7f, 1e7f};
  }

  void add_agent(const core::Agent& a, std::size_t index) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.userData.pointer = index;
    b2Body* body = world.CreateBody(&def);
    b2FixtureDef f;
    b2CircleShape circle;
    b2PolygonShape box;
    if (a.kind == core::AgentKind::pedestrian) {
      circle.m_radius = static_cast<float>(a.radius_m);
      f.shape = &circle;
    } else {
      box.SetAsBox(static_cast<float>(0.5 * a.length_m), static_cast<float>(0.5 * a.width_m));
      box.m_radius = 0.0f;
      f.shape = &box;
    }
    body->CreateFixture(&f);
    agents.push_back(body);
    place(index, core::agent_state(a, -1.0));
  }

  void place(std::size_t i, const core::AgentState& state) {
    b2Body* body = agents[i];
    if (body->IsEnabled() != state.present) body->SetEnabled(state.present);
    body->SetTransform(to_b2(state.pose.position()), static_cast<float>(state.pose.heading));
  }

  // The static obstacles near a box: the ground's fixtures only.
  struct Candidates : b2QueryCallback {
    b2Body* ground;
    std::vector<b2Fixture*> found;
    bool ReportFixture(b2Fixture* f) override {
      if (f->GetBody() == ground) found.push_back(f);
      return true;
    }
  };

  struct FirstHit : b2RayCastCallback {
    b2Body* car;
    b2Body* only = nullptr;  // when set, every other body is looked through
    float fraction = 2.0f;
    b2Body* body = nullptr;
    float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float at) override {
      if (f->GetBody() == car || (only && f->GetBody() != only)) return -1.0f;  // the sensor's own car: look through it
      fraction = at;
      body = f->GetBody();
      return at;  // clip the ray here: only nearer hits are reported from now on
    }
  };

  std::optional<World::RayHit> cast(const Eigen::Vector2d& from, double angle_rad, double range_m, b2Body* only) {
    const b2Vec2 a = to_b2(from);
    const b2Vec2 b = to_b2(from + range_m * Eigen::Vector2d(std::cos(angle_rad), std::sin(angle_rad)));
    if (b2DistanceSquared(a, b) <= b2_epsilon) return std::nullopt;
    FirstHit hit;
    hit.car = car;
    hit.only = only;
    world.RayCast(&hit, a, b);
    if (!hit.body) return std::nullopt;
    World::RayHit out;
    out.distance_m = static_cast<double>(hit.fraction) * range_m;
    if (hit.body != ground) out.agent = static_cast<std::size_t>(hit.body->GetUserData().pointer);
    return out;
  }

  Probe probe(const core::Pose& pose) {
    car->SetTransform(to_b2(pose.position()), static_cast<float>(pose.heading));
    const b2Transform& car_xf = car->GetTransform();
    b2AABB box;
    car_shape.ComputeAABB(&box, car_xf, 0);
    // The nearest shape within r of the car lies in its box grown by r: grow r
    // until what was found is nearer than r (a wide street among 10,000
    // obstacles then costs a few queries, not a scan of them all).
    for (float margin = kNearQueryMargin;; margin *= 4.0f) {
      Candidates near;
      near.ground = ground;
      const bool whole_world = margin > 1e6f;
      b2AABB query = box;
      query.lowerBound -= b2Vec2(margin, margin);
      query.upperBound += b2Vec2(margin, margin);
      world.QueryAABB(&near, whole_world ? everything : query);
      const Probe out = measure(near.found, car_xf);
      if (whole_world || out.clearance_m <= margin) return out;
    }
  }

  Probe measure(const std::vector<b2Fixture*>& candidates, const b2Transform& car_xf) {
    Probe out;
    double best = std::numeric_limits<double>::infinity();
    b2DistanceProxy car_proxy;
    car_proxy.Set(&car_shape, 0);
    for (b2Fixture* f : candidates) {
      const b2Shape* shape = f->GetShape();
      const b2Transform& xf = f->GetBody()->GetTransform();
      for (int32 child = 0; child < shape->GetChildCount(); ++child) {
        if (b2TestOverlap(&car_shape, 0, shape, child, car_xf, xf)) {
          out.contact = true;
          best = 0.0;
          continue;
        }
        b2DistanceInput input;
        input.proxyA = car_proxy;
        input.proxyB.Set(shape, child);
        input.transformA = car_xf;
        input.transformB = xf;
        input.useRadii = true;
        b2SimplexCache cache;
        cache.count = 0;
        b2DistanceOutput output;
        b2Distance(&output, &cache, &input);
        best = std::min(best, static_cast<double>(output.distance));
      }
    }
    out.clearance_m = best;
    return out;
  }
};

World::World(const core::Scenario& scenario) : impl_(std::make_unique<Impl>(scenario)) {}
World::~World() = default;
Probe World::probe(const core::Pose& pose) { return impl_->probe(pose); }

void World::place_agent(std::size_t i, const core::AgentState& state) { impl_->place(i, state); }

std::optional<Probe> World::probe_agent(std::size_t i, const core::Pose& pose) {
  b2Body* body = impl_->agents.at(i);
  if (!body->IsEnabled()) return std::nullopt;
  impl_->car->SetTransform(to_b2(pose.position()), static_cast<float>(pose.heading));
  return impl_->measure({body->GetFixtureList()}, impl_->car->GetTransform());
}

std::optional<World::RayHit> World::cast_ray(const Eigen::Vector2d& from, double angle_rad, double range_m) const {
  return impl_->cast(from, angle_rad, range_m, nullptr);
}

std::optional<double> World::cast_map_ray(const Eigen::Vector2d& from, double angle_rad, double range_m) const {
  const auto hit = impl_->cast(from, angle_rad, range_m, impl_->ground);
  return hit ? std::optional<double>(hit->distance_m) : std::nullopt;
}

}  // namespace parkstack::sim

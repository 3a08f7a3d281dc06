#include "world_layers.hpp"

#include <cmath>

#include "parkstack/render/palette.hpp"

namespace parkstack::render {

namespace {

using V = Eigen::Vector2d;

std::vector<V> positions(const core::Path& path) {
  std::vector<V> out;
  for (const auto& p : path.points) out.push_back(p.pose.position());
  return out;
}

bool has_direction(const core::Path& path, core::Direction d) {
  for (const auto& p : path.points)
    if (p.direction == d) return true;
  return false;
}

void add_pose_outline(Batches& out, const core::CarParams& body, const core::Pose& pose, double width_m, Rgba colour) {
  const auto corners = core::footprint_corners(body, pose);
  Triangles t;
  add_outline(t, {corners.begin(), corners.end()}, width_m);
  const V fwd(std::cos(pose.heading), std::sin(pose.heading));
  add_polyline(t, {pose.position(), pose.position() + 1.0 * fwd}, width_m);  // which way it faces
  out.push_back({std::move(t), colour});
}

// One polyline per single-direction stretch, coloured by direction.
void add_path(Batches& out, const core::Path& path, double width_m) {
  std::vector<V> run;
  auto flush = [&](core::Direction d) {
    Triangles t;
    add_polyline(t, run, width_m);
    out.push_back({std::move(t), colour_of(d == core::Direction::forward ? Layer::path_forward : Layer::path_reverse)});
    run.clear();
  };
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (i > 0 && path.points[i].direction != path.points[i - 1].direction) {
      run.push_back(path.points[i].pose.position());  // no gap at the cusp
      flush(path.points[i - 1].direction);
    }
    run.push_back(path.points[i].pose.position());
  }
  if (!path.points.empty()) flush(path.points.back().direction);
}

void add_car(Batches& out, const core::CarParams& car, const core::Pose& pose, double steer, const Pen& pen) {
  const core::CarParams body = core::without_margin(car);
  const auto corners = core::footprint_corners(body, pose);
  const Rgba colour = colour_of(Layer::car);
  Triangles fill, outline, wheels;
  add_polygon(fill, {corners.begin(), corners.end()});
  out.push_back({std::move(fill), with_alpha(colour, 0.22f)});  // the path under the car shows
  const V fwd(std::cos(pose.heading), std::sin(pose.heading)), left(-fwd.y(), fwd.x());
  const double half_track = 0.5 * car.width - 0.25, wheel = 0.35;
  auto add_wheel = [&](const V& centre, double angle) {
    const V d(std::cos(angle), std::sin(angle));
    add_polyline(wheels, {centre - wheel * d, centre + wheel * d}, 0.22);
  };
  const V rear = pose.position(), front = rear + car.wheelbase * fwd;
  for (double side : {-1.0, 1.0}) {
    add_wheel(rear + side * half_track * left, pose.heading);
    add_wheel(front + side * half_track * left, pose.heading + steer);
  }
  out.push_back({std::move(wheels), with_alpha(kInk, 0.75f)});
  add_outline(outline, {corners.begin(), corners.end()}, pen.m(2.5));
  add_polyline(outline, {rear, front + 0.6 * fwd}, pen.m(1.5));  // which way it faces
  out.push_back({std::move(outline), colour});
}

}  // namespace

std::vector<V> cusps_of(const core::Path& path) {
  std::vector<V> out;
  for (std::size_t i = 1; i < path.points.size(); ++i)
    if (path.points[i].direction != path.points[i - 1].direction) out.push_back(path.points[i].pose.position());
  return out;
}

std::vector<Layer> drawn_layers(const core::Scenario& s, const SceneLayers& plan, bool tree_drawn,
                                const SceneLayers& frame) {
  std::vector<Layer> out;
  const auto& o = s.obstacles;
  if (!o.circles.empty() || !o.segments.empty() || !o.polygons.empty()) out.push_back(Layer::obstacle);
  out.push_back(Layer::start);
  out.push_back(Layer::goal);
  if (tree_drawn) out.push_back(Layer::tree);
  if (!plan.path_before_opt.points.empty()) out.push_back(Layer::path_before_opt);
  if (has_direction(plan.path, core::Direction::forward)) out.push_back(Layer::path_forward);
  if (has_direction(plan.path, core::Direction::reverse)) out.push_back(Layer::path_reverse);
  if (!cusps_of(plan.path).empty()) out.push_back(Layer::cusp);
  if (!frame.trace.empty()) out.push_back(Layer::trace);
  if (frame.car) out.push_back(Layer::car);
  if (frame.lookahead) out.push_back(Layer::lookahead);
  if (!s.agents.empty()) {
    out.push_back(Layer::agent);
    out.push_back(Layer::agent_trail);
    out.push_back(Layer::seen);
  }
  if (!frame.beams.empty()) out.push_back(Layer::beam);
  return out;
}

Batches plan_batches(const core::Scenario& s, const SceneLayers& plan, const Pen& pen) {
  Batches b;
  Triangles bounds;
  add_outline(bounds, {{s.bounds.x_min, s.bounds.y_min}, {s.bounds.x_max, s.bounds.y_min},
                       {s.bounds.x_max, s.bounds.y_max}, {s.bounds.x_min, s.bounds.y_max}}, pen.m(1.0));
  b.push_back({std::move(bounds), with_alpha(colour_of(Layer::obstacle), 0.6f)});

  Triangles obstacles;
  for (const auto& c : s.obstacles.circles) add_disc(obstacles, c.center, c.radius, 48);
  for (const auto& g : s.obstacles.segments) add_polyline(obstacles, {g.a, g.b}, std::max(pen.m(3.0), 0.05));
  for (const auto& p : s.obstacles.polygons) add_polygon(obstacles, p.points);
  b.push_back({std::move(obstacles), colour_of(Layer::obstacle)});

  Triangles tree;
  for (const auto& edge : plan.tree) {
    std::vector<V> pts;
    for (const auto& p : edge) pts.push_back(p.position());
    add_polyline(tree, pts, pen.m(1.0), false);
  }
  b.push_back({std::move(tree), colour_of(Layer::tree)});

  const core::CarParams body = core::without_margin(s.car);
  add_pose_outline(b, body, s.init, pen.m(2.0), colour_of(Layer::start));
  add_pose_outline(b, body, s.goal, pen.m(3.0), colour_of(Layer::goal));

  Triangles before;
  add_polyline(before, positions(plan.path_before_opt), pen.m(2.0));
  b.push_back({std::move(before), colour_of(Layer::path_before_opt)});
  add_path(b, plan.path, pen.m(4.0));
  Triangles rings, dots;  // cusps: yellow dots ringed in ink, a shape no other layer has
  for (const V& c : cusps_of(plan.path)) {
    add_disc(rings, c, pen.m(5.5), 20);
    add_disc(dots, c, pen.m(4.0), 20);
  }
  b.push_back({std::move(rings), kInk});
  b.push_back({std::move(dots), colour_of(Layer::cusp)});
  return b;
}

Batches frame_batches(const core::Scenario& s, const SceneLayers& L, const Pen& pen) {
  Batches b;
  // The trace has a pose per 10 ms step: a point every 2 px is plenty. Thin and on top of
  // the wider path, so the tracking error shows as the gap between them.
  std::vector<V> driven;
  for (const auto& p : L.trace)
    if (driven.empty() || (p.position() - driven.back()).norm() >= pen.m(2.0)) driven.push_back(p.position());
  if (!L.trace.empty()) driven.push_back(L.trace.back().position());
  Triangles trace;
  add_polyline(trace, driven, pen.m(1.5));
  b.push_back({std::move(trace), colour_of(Layer::trace)});
  Triangles beams, hits;
  for (const auto& [from, to] : L.beams) add_polyline(beams, {from, to}, pen.m(0.75), false);
  for (const auto& p : L.hits) add_disc(hits, p, pen.m(1.8), 8);
  b.push_back({std::move(beams), with_alpha(colour_of(Layer::beam), 0.6f)});
  b.push_back({std::move(hits), colour_of(Layer::beam)});
  Triangles trails, agents, seen;
  for (const auto& a : L.agents) {
    add_polyline(trails, a.trail, pen.m(1.5));
    for (const auto& c : a.outline.circles) add_disc(agents, c.center, c.radius, 24);
    for (const auto& p : a.outline.polygons) add_polygon(agents, p.points);
  }
  for (const auto& p : L.seen) add_disc(seen, p, pen.m(2.5), 8);
  b.push_back({std::move(trails), colour_of(Layer::agent_trail)});
  b.push_back({std::move(agents), colour_of(Layer::agent)});
  if (L.car) add_car(b, s.car, *L.car, L.steer_rad, pen);
  b.push_back({std::move(seen), colour_of(Layer::seen)});
  if (L.lookahead) {
    Triangles ring, dot;
    add_disc(ring, *L.lookahead, pen.m(6.0), 20);
    add_disc(dot, *L.lookahead, pen.m(4.5), 20);
    b.push_back({std::move(ring), kInk});
    b.push_back({std::move(dot), colour_of(Layer::lookahead)});
  }
  return b;
}

Batches grid_batches(const core::Bounds& v, double step, const Pen& pen) {
  Triangles lines;
  for (double x = std::ceil(v.x_min / step) * step; x <= v.x_max; x += step)
    add_polyline(lines, {{x, v.y_min}, {x, v.y_max}}, pen.m(1.0), false);
  for (double y = std::ceil(v.y_min / step) * step; y <= v.y_max; y += step)
    add_polyline(lines, {{v.x_min, y}, {v.x_max, y}}, pen.m(1.0), false);
  return {{std::move(lines), {0.55f, 0.6f, 0.7f, 0.35f}}};
}

void draw(Canvas& canvas, const Camera& camera, const Batches& batches) {
  for (const auto& [triangles, colour] : batches) canvas.triangles(camera, triangles, colour);
}

}  // namespace parkstack::render

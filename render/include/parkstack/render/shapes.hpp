#pragma once
// Shapes as flat triangle lists (3 vertices each), in world coordinates.
#include <vector>

#include <Eigen/Core>

namespace parkstack::render {

using Triangles = std::vector<Eigen::Vector2d>;

void add_disc(Triangles& out, const Eigen::Vector2d& centre, double radius, int segments = 32);
/// A polyline of the given width; round joins hide the gaps at sharp turns
/// (thin lines do without: they cost many triangles and no one sees them).
void add_polyline(Triangles& out, const std::vector<Eigen::Vector2d>& points, double width, bool round_joins = true);
/// A filled simple polygon (convex or not).
void add_polygon(Triangles& out, const std::vector<Eigen::Vector2d>& points);
/// The outline of a closed polygon.
void add_outline(Triangles& out, std::vector<Eigen::Vector2d> points, double width);

}  // namespace parkstack::render

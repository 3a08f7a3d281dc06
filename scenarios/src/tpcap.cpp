// The TPCAP benchmark's case format (scenarios/README.md, "TPCAP"): a flat list of
// numbers. The case is recentred on its initial pose before any geometry, so
// cases near 1e9 m keep their precision (Box2D works in 32-bit floats).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "parkstack/core/error.hpp"
#include "parkstack/core/geometry.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/scenarios/validate.hpp"

namespace parkstack::scenarios {

namespace {

// The benchmark's vehicle (not stored in the files).
core::CarParams tpcap_car() {
  core::CarParams car;
  car.length = 4.689;
  car.width = 1.942;
  car.wheelbase = 2.8;
  car.rear_overhang = 0.929;
  car.min_turning_radius = 2.8 / std::tan(0.7);
  return car;
}

// Margin around the bounding box of start, goal and obstacles (README: 8 to 15 m).
constexpr double kBoundsMargin = 10.0;
constexpr double kMaxAbsCoordinate = 1e12;

std::vector<double> read_numbers(const std::string& text, const std::string& where) {
  std::vector<double> out;
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto is_sep = [](char c) { return c == ',' || c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (i < n) {
    while (i < n && is_sep(text[i])) ++i;
    if (i >= n) break;
    std::size_t j = i;
    while (j < n && !is_sep(text[j])) ++j;
    double v = 0.0;
    const char* first = text.data() + i;
    const char* last = text.data() + j;
    if (*first == '+') ++first;  // from_chars refuses a leading '+'
    const auto [ptr, ec] = std::from_chars(first, last, v);
    const std::string field = "value " + std::to_string(out.size() + 1);
    if (ec != std::errc() || ptr != last)
      throw core::InputError(where, field, "not a number: '" + text.substr(i, std::min<std::size_t>(j - i, 40)) + "'");
    if (!std::isfinite(v) || std::abs(v) > kMaxAbsCoordinate)
      throw core::InputError(where, field, "not a finite number of magnitude at most 1e12");
    out.push_back(v);
    i = j;
  }
  return out;
}

// "1 repeated vertex, the closing vertex and 2 collinear vertices removed".
std::string cleanup_text(const core::PolygonCleanup& c) {
  std::vector<std::string> parts;
  auto count = [](std::size_t n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? " vertex" : " vertices");
  };
  if (c.repeated) parts.push_back(count(c.repeated, "repeated"));
  if (c.closing) parts.push_back("the closing vertex (equal to the first)");
  if (c.collinear) parts.push_back(count(c.collinear, "collinear"));
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return out + " removed";
}

}  // namespace

core::Scenario parse_tpcap(const std::string& text, const std::string& where) { return parse_tpcap_file(text, where).scenario; }

ScenarioFile parse_tpcap_file(const std::string& text, const std::string& where) {
  const std::vector<double> v = read_numbers(text, where);
  if (v.size() < 7)
    throw core::InputError(where, "header", "needs x0, y0, theta0, xf, yf, thetaf and the polygon count; got " +
                                                std::to_string(v.size()) + " values");
  auto count_at = [&](std::size_t index, const std::string& what, double min) {
    const double c = v[index];
    if (c != std::floor(c) || c < min || c > 1e6)
      throw core::InputError(where, "value " + std::to_string(index + 1) + " (" + what + ")",
                             "must be an integer >= " + std::to_string(static_cast<int>(min)));
    return static_cast<std::size_t>(c);
  };
  for (const std::size_t index : {std::size_t{2}, std::size_t{5}})
    if (std::abs(v[index]) > kMaxHeadingRad)
      throw core::InputError(where, "value " + std::to_string(index + 1) + (index == 2 ? " (theta0)" : " (thetaf)"),
                             "looks like degrees: headings are in radians");
  const std::size_t m = count_at(6, "polygon count", 0);
  if (v.size() < 7 + m)
    throw core::InputError(where, "header", "file ends inside the list of vertex counts");
  std::size_t expected = 7 + m;
  std::vector<std::size_t> counts;
  for (std::size_t k = 0; k < m; ++k) {
    counts.push_back(count_at(7 + k, "vertex count of polygon " + std::to_string(k + 1), 3));
    expected += 2 * counts.back();
  }
  if (v.size() != expected)
    throw core::InputError(where, "vertices", "expected " + std::to_string(expected) + " values from the counts, found " +
                                                  std::to_string(v.size()));

  ScenarioFile file{where, {}, {}, {}};
  core::Scenario& s = file.scenario;
  s.car = tpcap_car();
  s.origin_offset = {v[0], v[1]};
  const double ox = v[0], oy = v[1];
  s.init = {0.0, 0.0, core::normalize_angle(v[2])};
  s.goal = {v[3] - ox, v[4] - oy, core::normalize_angle(v[5])};
  std::size_t at = 7 + m;
  for (std::size_t k = 0; k < m; ++k) {
    core::Polygon poly;
    for (std::size_t p = 0; p < counts[k]; ++p, at += 2) poly.points.push_back({v[at] - ox, v[at + 1] - oy});
    const std::string pointer = "/polygons/" + std::to_string(k) + "/points";
    const core::PolygonCleanup cleaned = core::clean_polygon(poly.points);
    if (poly.points.size() < 3)
      throw core::InputError(where, pointer, "fewer than 3 distinct vertices (polygon " + std::to_string(k + 1) + " of the file)");
    if (cleaned.any())
      file.notes.push_back("polygon " + std::to_string(k + 1) + " (" + pointer + "): " + cleanup_text(cleaned));
    s.obstacles.polygons.push_back(std::move(poly));
  }

  Eigen::Vector2d lo = s.goal.position().cwiseMin(Eigen::Vector2d::Zero());
  Eigen::Vector2d hi = s.goal.position().cwiseMax(Eigen::Vector2d::Zero());
  for (const auto& poly : s.obstacles.polygons)
    for (const auto& p : poly.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  s.bounds = {lo.x() - kBoundsMargin, hi.x() + kBoundsMargin, lo.y() - kBoundsMargin, hi.y() + kBoundsMargin};
  validate(s, where);
  return file;
}

}  // namespace parkstack::scenarios

#include "parkstack/planner/options.hpp"

#include <utility>

namespace parkstack::planner {

namespace {
constexpr std::pair<PlannerKind, const char*> kPlanners[] = {
    {PlannerKind::arrt, "arrt"},
    {PlannerKind::ompl_rrtconnect, "ompl-rrtconnect"},
    {PlannerKind::ompl_rrtstar, "ompl-rrtstar"},
    {PlannerKind::ompl_informed_rrtstar, "ompl-informed-rrtstar"},
    {PlannerKind::ompl_bitstar, "ompl-bitstar"},
    {PlannerKind::hybrid_astar, "hybrid-astar"},
    {PlannerKind::portfolio, "portfolio"}};
constexpr std::pair<NearestNeighbor, const char*> kNns[] = {
    {NearestNeighbor::euclidean, "euclidean"},
    {NearestNeighbor::reeds_shepp, "reeds_shepp"},
    {NearestNeighbor::reeds_shepp_same_heading, "reeds_shepp_same_heading"}};
constexpr std::pair<Optimization, const char*> kOpts[] = {
    {Optimization::dijkstra, "dijkstra"}, {Optimization::smart, "smart"}, {Optimization::none, "none"}};
constexpr std::pair<RsSolver, const char*> kRsSolvers[] = {{RsSolver::ours, "ours"}, {RsSolver::ompl, "ompl"}};

template <typename E, std::size_t N>
const char* name_of(const std::pair<E, const char*> (&table)[N], E e) {
  for (const auto& [v, n] : table)
    if (v == e) return n;
  return "?";
}
template <typename E, std::size_t N>
std::optional<E> parse_name(const std::pair<E, const char*> (&table)[N], const std::string& s) {
  for (const auto& [v, n] : table)
    if (s == n) return v;
  return std::nullopt;
}
template <typename E, std::size_t N>
std::vector<std::string> names(const std::pair<E, const char*> (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.second);
  return out;
}
}  // namespace

std::vector<std::string> planner_names() { return names(kPlanners); }
std::vector<std::string> nn_names() { return names(kNns); }
std::vector<std::string> opt_names() { return names(kOpts); }
std::vector<std::string> rs_names() { return names(kRsSolvers); }
const char* to_string(RsSolver k) { return name_of(kRsSolvers, k); }
std::optional<RsSolver> parse_rs(const std::string& s) { return parse_name(kRsSolvers, s); }
const char* to_string(PlannerKind k) { return name_of(kPlanners, k); }
const char* to_string(NearestNeighbor k) { return name_of(kNns, k); }
const char* to_string(Optimization k) { return name_of(kOpts, k); }
std::optional<PlannerKind> parse_planner(const std::string& s) { return parse_name(kPlanners, s); }
std::optional<NearestNeighbor> parse_nn(const std::string& s) { return parse_name(kNns, s); }
std::optional<Optimization> parse_opt(const std::string& s) { return parse_name(kOpts, s); }

}  // namespace parkstack::planner

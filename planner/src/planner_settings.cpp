#include "parkstack/planner/planner_settings.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "parkstack/core/closest_name.hpp"
#include "parkstack/core/number_text.hpp"
#include "parkstack/planner/closed_loop_budget.hpp"

namespace parkstack::planner {

namespace {

constexpr double kNoMax = std::numeric_limits<double>::infinity();

// The planners a row applies to, from the one rule of options.hpp.
template <class Takes>
constexpr PlannerSet planners_where(Takes takes) {
  PlannerSet set = 0;
  for (const PlannerKind k : {PlannerKind::arrt, PlannerKind::ompl_rrtconnect, PlannerKind::ompl_rrtstar, PlannerKind::ompl_informed_rrtstar,
                              PlannerKind::ompl_bitstar, PlannerKind::hybrid_astar, PlannerKind::portfolio})
    if (takes(k)) set |= planner_bit(k);
  return set;
}
constexpr PlannerSet kEvery = planners_where([](PlannerKind) { return true; });
constexpr PlannerSet kArrtSettings = planners_where(takes_arrt_settings);
constexpr PlannerSet kHybridSettings = planners_where(takes_hybrid_settings);
constexpr PlannerSet kArrtAlone = planner_bit(PlannerKind::arrt);
constexpr PlannerSet kHybridAlone = planner_bit(PlannerKind::hybrid_astar);  // not the portfolio, whose others reverse
constexpr PlannerSet kAnytime = planners_where([](PlannerKind k) { return !takes_hybrid_settings(k); });

// The names of an enum's values, as options.hpp spells them.
template <class E> struct Names;
template <> struct Names<PlannerKind> {
  static std::vector<std::string> all() { return planner_names(); }
  static std::optional<PlannerKind> parse(const std::string& s) { return parse_planner(s); }
};
template <> struct Names<Optimization> {
  static std::vector<std::string> all() { return opt_names(); }
  static std::optional<Optimization> parse(const std::string& s) { return parse_opt(s); }
};
template <> struct Names<NearestNeighbor> {
  static std::vector<std::string> all() { return nn_names(); }
  static std::optional<NearestNeighbor> parse(const std::string& s) { return parse_nn(s); }
};
template <> struct Names<RsSolver> {
  static std::vector<std::string> all() { return rs_names(); }
  static std::optional<RsSolver> parse(const std::string& s) { return parse_rs(s); }
};

// A row whose type, get and put follow from the member `field` reaches (a generic
// lambda [](auto& o) -> auto& { return o.member; }).
template <class Field>
PlannerSetting row(PlannerSetting r, Field field) {
  using T = std::remove_cvref_t<decltype(field(std::declval<PlannerOptions&>()))>;
  if constexpr (std::is_same_v<T, double>) {
    r.type = SettingType::number;
    r.get = [field](const PlannerOptions& o) { return SettingValue(field(o)); };
    r.put = [field](PlannerOptions& o, const SettingValue& v) { field(o) = std::get<double>(v); };
  } else if constexpr (std::is_same_v<T, int>) {
    r.type = SettingType::whole;
    r.get = [field](const PlannerOptions& o) { return SettingValue(static_cast<double>(field(o))); };
    r.put = [field](PlannerOptions& o, const SettingValue& v) { field(o) = static_cast<int>(std::get<double>(v)); };
  } else if constexpr (std::is_same_v<T, bool>) {
    r.type = SettingType::toggle;
    r.get = [field](const PlannerOptions& o) { return SettingValue(field(o)); };
    r.put = [field](PlannerOptions& o, const SettingValue& v) { field(o) = std::get<bool>(v); };
  } else if constexpr (std::is_same_v<T, std::optional<std::int64_t>>) {
    r.type = SettingType::count;
    r.get = [field](const PlannerOptions& o) {
      return field(o) ? SettingValue(static_cast<double>(*field(o))) : SettingValue(std::monostate{});
    };
    r.put = [field](PlannerOptions& o, const SettingValue& v) {
      if (std::holds_alternative<std::monostate>(v)) field(o).reset();
      else field(o) = static_cast<std::int64_t>(std::get<double>(v));
    };
  } else {
    static_assert(std::is_enum_v<T>, "a setting is a number, a whole number, a count, a switch or a name");
    r.type = SettingType::name;
    r.names = Names<T>::all();
    r.get = [field](const PlannerOptions& o) { return SettingValue(std::string(to_string(field(o)))); };
    r.put = [field](PlannerOptions& o, const SettingValue& v) { field(o) = *Names<T>::parse(std::get<std::string>(v)); };
  }
  return r;
}

#define PARKSTACK_MEMBER(path) [](auto& o) -> auto& { return o.path; }

// In the order of plan.json's config (its text is hashed into the resume key of a run).
std::vector<PlannerSetting> make_table() {
  using G = SettingGroup;
  return {
      row({.key = "planner", .flag = "--planner", .doc = "Planner", .group = G::base, .planners = kEvery}, PARKSTACK_MEMBER(planner)),
      row({.key = "opt", .flag = "--opt", .doc = "Path optimisation", .group = G::base, .planners = kEvery}, PARKSTACK_MEMBER(opt)),
      row({.key = "rs", .flag = "--rs", .doc = "Reeds-Shepp solver of every steer, cost and check (ompl: OMPL's, the oracle)",
           .group = G::base, .planners = kEvery},
          PARKSTACK_MEMBER(rs)),
      row({.key = "time_budget_s", .flag = "--time-budget", .unit = "s", .doc = "Planning time budget, wall clock", .group = G::base,
           .planners = kEvery, .min = 0.0, .max = kNoMax, .above_min = true},
          PARKSTACK_MEMBER(time_budget_s)),
      row({.key = "max_iterations", .flag = "--iterations",
           .doc = "Planning iteration budget of each stage (deterministic: the same plan on any machine)",
           .group = G::base, .planners = kEvery, .min = 0.0, .max = 1e15},
          PARKSTACK_MEMBER(max_iterations)),
      row({.key = "anytime", .flag = "--anytime", .doc = "Keep improving until the budget ends", .group = G::base, .planners = kAnytime,
           .not_taken_because = "Hybrid A* has no anytime mode: its first path is its answer"},
          PARKSTACK_MEMBER(anytime)),
      row({.key = "goal_dist_m", .flag = "--goal-dist", .unit = "m",
           .doc = "GFDIST: how near the goal a path must end (the scenario's tolerance caps it)", .group = G::base, .planners = kEvery,
           .min = 0.0, .max = 10.0, .above_min = true},
          PARKSTACK_MEMBER(goal_dist_m)),
      row({.key = "goal_angle_rad", .flag = "--goal-angle", .unit = "rad",
           .doc = "GFANGLE: how near the goal's heading a path must end (the scenario's tolerance caps it)", .group = G::base,
           .planners = kEvery, .min = 0.0, .max = 3.15, .above_min = true},
          PARKSTACK_MEMBER(goal_angle_rad)),
      row({.key = "sweep_step_m", .flag = "--sweep-step", .unit = "m",
           .doc = "Most a footprint corner moves between the poses a motion's check tests", .group = G::base, .planners = kEvery,
           .min = 1e-4, .max = 1.0},
          PARKSTACK_MEMBER(sweep_step_m)),
      row({.key = "path_step_m", .flag = "--path-step", .unit = "m", .doc = "Spacing of the returned path's samples", .group = G::base,
           .planners = kEvery, .min = 1e-3, .max = 1.0},
          PARKSTACK_MEMBER(path_step_m)),
      row({.key = "refine_iterations", .flag = "--refine-iterations",
           .doc = "Iterations of improvement after the first path; 0: stop at the first path, the paper's mode", .group = G::quality,
           .planners = kArrtAlone, .min = 0, .max = 1e9},
          PARKSTACK_MEMBER(refine_iterations)),
      row({.key = "cusp_penalty_m", .flag = "--cusp-penalty", .unit = "m",
           .doc = "Charged per cusp when choosing the best path and in the Dijkstra optimisation; 0: length only, the paper's cost",
           .group = G::quality, .planners = kEvery, .min = 0.0, .max = 1000.0},
          PARKSTACK_MEMBER(cusp_penalty_m)),
      row({.key = "reverse_factor", .flag = "--reverse-factor",
           .doc = "A metre in reverse costs this many metres, when choosing the best path, in the Dijkstra optimisation, the "
                  "polish and the quality mode's Hybrid A* stage; 1: length only, the paper's cost",
           .group = G::quality, .planners = kEvery, .min = 1.0, .max = 100.0},
          PARKSTACK_MEMBER(reverse_factor)),
      row({.key = "long_reverse_m", .flag = "--long-reverse", .unit = "m",
           .doc = "A reverse stretch longer than this gets a forward approach where one is found and cheaper with the long "
                  "reverse penalty",
           .group = G::quality, .planners = kArrtAlone, .min = 0.0, .max = 1000.0, .above_min = true},
          PARKSTACK_MEMBER(long_reverse_m)),
      row({.key = "long_reverse_penalty", .flag = "--long-reverse-penalty",
           .doc = "Charged per metre of a reverse stretch beyond --long-reverse when a forward approach is weighed against "
                  "it; 0: no forward approach, the paper's mode",
           .group = G::quality, .planners = kArrtAlone, .min = 0.0, .max = 1000.0},
          PARKSTACK_MEMBER(long_reverse_penalty)),
      row({.key = "hybrid_refine_expansions", .flag = "--hybrid-refine-expansions",
           .doc = "Expansions of each of two Hybrid A* searches run beside the Accelerated RRT* (a second thread), whose path is "
                  "kept when its manoeuvre (length + cusp penalty per cusp) is cheaper; 0: none",
           .group = G::quality, .planners = kArrtAlone, .min = 0, .max = 1e9},
          PARKSTACK_MEMBER(hybrid_refine_expansions)),
      row({.key = "polish_tries", .flag = "--polish-tries",
           .doc = "Tries of the waypoint polish after the optimisation: move one waypoint or join two by one RS path, kept when the "
                  "manoeuvre is cheaper and collision-free; 0: none",
           .group = G::quality, .planners = kEvery, .min = 0, .max = 1e9},
          PARKSTACK_MEMBER(polish_tries)),
      row({.key = "nn", .flag = "--nn", .doc = "Nearest neighbour", .group = G::arrt, .planners = kArrtSettings}, PARKSTACK_MEMBER(arrt.nn)),
      row({.key = "node_spacing_m", .flag = "--node-spacing", .unit = "m", .doc = "Arc length between the new nodes of one Steer",
           .group = G::arrt, .planners = kArrtSettings, .min = 1e-3, .max = kNoMax},
          PARKSTACK_MEMBER(arrt.node_spacing_m)),
      row({.key = "near_radius_max_m", .flag = "--near-radius", .unit = "m", .doc = "Eta: the cap of the RRT* near radius",
           .group = G::arrt, .planners = kArrtSettings, .min = 1e-3, .max = kNoMax},
          PARKSTACK_MEMBER(arrt.near_radius_max_m)),
      row({.key = "iy_step_m", .flag = "--iy-step", .unit = "m", .doc = "IYSTEP: the bucket height of the y-bucketed index",
           .group = G::arrt, .planners = kArrtSettings, .min = 1e-3, .max = kNoMax},
          PARKSTACK_MEMBER(arrt.iy_step_m)),
      row({.key = "nn_brute_force", .flag = "--nn-brute-force",
           .doc = "Reeds-Shepp nearest neighbour: solve every node, as the paper did (same result, slower)", .group = G::arrt,
           .planners = kArrtSettings},
          PARKSTACK_MEMBER(arrt.nn_brute_force)),
      row({.key = "goal_bias", .flag = "--goal-bias", .doc = "Fraction of samples drawn near the goal; 0: the paper's uniform sampling",
           .group = G::arrt, .planners = kArrtSettings, .min = 0.0, .max = 1.0},
          PARKSTACK_MEMBER(arrt.goal_bias)),
      row({.key = "goal_tree", .flag = "--goal-tree",
           .doc = "Grow a second tree from the goal and join the two (not in the paper: its single tree)", .group = G::arrt,
           .planners = kArrtSettings},
          PARKSTACK_MEMBER(arrt.goal_tree)),
      row({.key = "heading_bins", .flag = "--heading-bins", .doc = "Heading cells over a full turn", .group = G::hybrid,
           .planners = kHybridSettings, .min = 4, .max = 3600},
          PARKSTACK_MEMBER(hybrid.heading_bins)),
      row({.key = "cell_size_m", .flag = "--cell-size", .unit = "m", .doc = "x and y cell of the search", .group = G::hybrid,
           .planners = kHybridSettings, .min = 0.01, .max = 10.0},
          PARKSTACK_MEMBER(hybrid.cell_size_m)),
      row({.key = "contact_refinement", .flag = "--contact-refinement",
           .doc = "Lattice refinement for poses reached by a shortened primitive; 1: none", .group = G::hybrid,
           .planners = kHybridSettings, .min = 1, .max = 100},
          PARKSTACK_MEMBER(hybrid.contact_refinement)),
      row({.key = "reverse_penalty", .flag = "--reverse-penalty", .doc = "Cost multiplier of driving in reverse", .group = G::hybrid,
           .planners = kHybridSettings, .min = 1.0, .max = 100.0},
          PARKSTACK_MEMBER(hybrid.reverse_penalty)),
      row({.key = "turn_penalty", .flag = "--turn-penalty", .doc = "Cost multiplier of driving on an arc", .group = G::hybrid,
           .planners = kHybridSettings, .min = 1.0, .max = 100.0},
          PARKSTACK_MEMBER(hybrid.turn_penalty)),
      row({.key = "steer_change_penalty_m", .flag = "--steer-change-penalty", .unit = "m", .doc = "Cost added when the steering changes",
           .group = G::hybrid, .planners = kHybridSettings, .min = 0.0, .max = 1000.0},
          PARKSTACK_MEMBER(hybrid.steer_change_penalty_m)),
      row({.key = "gear_change_penalty_m", .flag = "--gear-change-penalty", .unit = "m", .doc = "Cost added at every cusp",
           .group = G::hybrid, .planners = kHybridSettings, .min = 0.0, .max = 1000.0},
          PARKSTACK_MEMBER(hybrid.gear_change_penalty_m)),
      row({.key = "analytic_ratio", .flag = "--analytic-ratio", .doc = "Try the RS shot every h / (ratio x cell) expansions",
           .group = G::hybrid, .planners = kHybridSettings, .min = 1e-3, .max = 1e6},
          PARKSTACK_MEMBER(hybrid.analytic_ratio)),
      row({.key = "heuristic_cell_m", .flag = "--heuristic-cell", .unit = "m", .doc = "Cell of the 2D obstacle-distance heuristic",
           .group = G::hybrid, .planners = kHybridSettings, .min = 0.01, .max = 10.0},
          PARKSTACK_MEMBER(hybrid.heuristic_cell_m)),
      row({.key = "heuristic_weight", .flag = "--heuristic-weight",
           .doc = "Weight of the heuristic (weighted A*): less search, for a path at most about this times the cheapest; 1: A*",
           .group = G::hybrid, .planners = kHybridSettings, .min = 1.0, .max = 100.0},
          PARKSTACK_MEMBER(hybrid.heuristic_weight)),
      row({.key = "from_tighter_end", .flag = "--from-tighter-end",
           .doc = "Search from whichever of init and goal has less clearance", .group = G::hybrid, .planners = kHybridSettings,
           .flag_takes_word = true},
          PARKSTACK_MEMBER(hybrid.from_tighter_end)),
      row({.key = "forward_only", .flag = "--forward-only",
           .doc = "Drive forward only: no reverse primitive, no RS shot that reverses (searches from init, no optimisation)",
           .group = G::hybrid, .planners = kHybridAlone},
          PARKSTACK_MEMBER(hybrid.forward_only)),
  };
}

#undef PARKSTACK_MEMBER

std::vector<PlannerSetting>& table() {
  static std::vector<PlannerSetting> rows = make_table();
  return rows;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& names, const char* between) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : between) + n;
  return out;
}

std::vector<std::string> planners_of(PlannerSet set) {
  std::vector<std::string> out;
  for (const std::string& name : planner_names())
    if (set & planner_bit(*parse_planner(name))) out.push_back(name);
  return out;
}

}  // namespace

std::span<const PlannerSetting> planner_settings() { return table(); }

const PlannerSetting* find_planner_setting(std::string_view key) {
  for (const PlannerSetting& r : table())
    if (r.key == key) return &r;
  return nullptr;
}

bool applies_to(const PlannerSetting& row, PlannerKind planner) { return (row.planners & planner_bit(planner)) != 0; }

bool applies_to_every_planner(const PlannerSetting& row) { return row.planners == kEvery; }

std::string applies_text(const PlannerSetting& row) {
  return row.planners == kEvery ? "every planner" : joined(planners_of(row.planners), ", ");
}

std::string range_text(const PlannerSetting& row) {
  switch (row.type) {
    case SettingType::toggle: return "true | false";
    case SettingType::name: return joined(row.names, " | ");
    default: break;
  }
  const std::string low = number_text(row.min);
  std::string out = std::isinf(row.max) ? (row.above_min ? "> " : ">= ") + low
                                        : (row.above_min ? "(" : "[") + low + ", " + number_text(row.max) + "]";
  if (row.type == SettingType::count) out += ", or none";
  return out;
}

std::string value_problem(const PlannerSetting& row, const SettingValue& v) {
  switch (row.type) {
    case SettingType::toggle:
      return std::holds_alternative<bool>(v) ? "" : "must be true or false";
    case SettingType::name:
      if (!std::holds_alternative<std::string>(v)) return "must be a name";
      for (const auto& n : row.names)
        if (std::get<std::string>(v) == n) return "";
      return "unknown name (known: " + joined(row.names, " | ") + ")";
    default: break;
  }
  if (row.type == SettingType::count && std::holds_alternative<std::monostate>(v)) return "";
  if (!std::holds_alternative<double>(v) || !std::isfinite(std::get<double>(v))) return "must be a number";
  const double x = std::get<double>(v);
  const bool below = row.above_min ? !(x > row.min) : !(x >= row.min);
  if (below || x > row.max) {
    if (std::isinf(row.max)) return (row.above_min ? "must be above " : "must be at least ") + number_text(row.min);
    return "must be in " + range_text(row);
  }
  if (row.type != SettingType::number && x != std::floor(x)) return "must be a whole number";
  return "";
}

std::optional<SettingValue> value_of_text(const PlannerSetting& row, const std::string& text) {
  switch (row.type) {
    case SettingType::toggle:
      if (text == "true") return SettingValue(true);
      if (text == "false") return SettingValue(false);
      return std::nullopt;
    case SettingType::name: return SettingValue(text);
    default: break;
  }
  if (row.type == SettingType::count && text == "none") return SettingValue(std::monostate{});
  const std::optional<double> v = core::finite_number(text);
  if (!v) return std::nullopt;
  return SettingValue(*v);
}

std::string value_text(const SettingValue& v) {
  if (std::holds_alternative<std::monostate>(v)) return "none";
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const double* d = std::get_if<double>(&v)) return core::exact_text(*d);
  return std::get<std::string>(v);
}

std::string planner_schema_json() {
  using ojson = nlohmann::ordered_json;
  ojson properties;
  for (const PlannerSetting& r : table()) {
    ojson p;
    const PlannerOptions defaults;
    if (r.type == SettingType::name) {
      p["enum"] = r.names;
    } else if (r.type == SettingType::toggle) {
      p["type"] = "boolean";
    } else {
      p["type"] = r.type == SettingType::number ? ojson("number") : r.type == SettingType::whole ? ojson("integer")
                                                                                               : ojson::array({"integer", "null"});
      p[r.above_min ? "exclusiveMinimum" : "minimum"] = r.min;
      if (!std::isinf(r.max)) p["maximum"] = r.max;
    }
    const std::string unit = r.unit.empty() ? "" : r.unit + "; ";
    p["description"] = r.doc + " (" + unit + applies_text(r) + "; default " + value_text(r.get(defaults)) + ")";
    properties[r.key] = p;
  }
  properties["quality"] = {{"type", "boolean"},
                           {"description",
                            "The quality mode's preset (docs/planner.md, \"Quality mode\") under the other keys of the "
                            "configuration (arrt; default false, the paper's mode; true in a run-mode experiment with arrt)"}};
  ojson planner = {{"type", "object"}, {"additionalProperties", false}, {"properties", properties}};
  return planner.dump(1);
}

std::string unknown_key_text(const std::string& key) {
  std::vector<std::string> keys{"quality"};
  for (const PlannerSetting& r : table()) keys.push_back(r.key);
  const auto near = core::closest_name(key, keys);
  return "unknown key (" + (near ? "did you mean '" + *near + "'? " : std::string()) + "`parkstack params --planner` lists them)";
}

SettingProblem apply_settings(PlannerOptions& o, const SettingsRequest& request, std::string_view planner_word) {
  const std::string word(planner_word);
  // Every value checked first; the planner in force decides the default mode.
  std::optional<bool> quality;
  PlannerKind planner = o.planner;
  bool iterations_given = false;
  bool time_given = false;
  for (const GivenSetting& g : request.given) {
    if (g.key == "quality") {
      if (!std::holds_alternative<bool>(g.value)) return {g.key, "must be true or false"};
      quality = std::get<bool>(g.value);
      continue;
    }
    const PlannerSetting* r = find_planner_setting(g.key);
    if (!r) return {g.key, unknown_key_text(g.key)};
    if (std::string problem = value_problem(*r, g.value); !problem.empty()) return {g.key, problem};
    if (r->key == "planner") planner = *parse_planner(std::get<std::string>(g.value));
    iterations_given |= r->key == "max_iterations";
    time_given |= r->key == "time_budget_s";
  }
  const bool preset = quality.value_or(quality_by_default(request.default_mode, planner));
  if (preset) apply_quality_mode(o);
  for (const GivenSetting& g : request.given)
    if (g.key != "quality") find_planner_setting(g.key)->put(o, g.value);
  // A setting of another planner is an error, not ignored.
  for (const GivenSetting& g : request.given) {
    if (g.key == "quality") continue;
    const PlannerSetting& r = *find_planner_setting(g.key);
    if (applies_to(r, o.planner)) continue;
    if (!r.not_taken_because.empty()) return {g.key, r.not_taken_because};
    return {g.key, "applies to " + word + " " + joined(planners_of(r.planners), " or ") + " only, not " + to_string(o.planner)};
  }
  if (preset && o.planner != PlannerKind::arrt)
    return {"quality", "applies to " + word + " arrt only, not " + std::string(to_string(o.planner))};
  if (request.closed_loop) apply_closed_loop_budget(o, iterations_given, time_given);
  return {};
}

}  // namespace parkstack::planner

namespace parkstack::planner::testing {

ExtraPlannerSetting::ExtraPlannerSetting(PlannerSetting row) { table().push_back(std::move(row)); }
ExtraPlannerSetting::~ExtraPlannerSetting() { table().pop_back(); }

}  // namespace parkstack::planner::testing

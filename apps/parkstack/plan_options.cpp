#include "plan_options.hpp"

#include "flag_checks.hpp"
#include "parkstack/core/error.hpp"

namespace parkstack::app {

void add_plan_flags(CLI::App& app, PlanFlags& f, bool with_seed, DefaultMode mode) {
  f.default_mode = mode;
  if (with_seed) app.add_option("--seed", f.seed, "Seed of every random choice (default: the scenario's, else 1)");
  auto& o = f.option;
  o.time_budget = app.add_option("--time-budget", f.time_budget_s, "Planning time budget (s)")->check(number_check(0.0));
  o.iterations = app.add_option("--iterations", f.iterations, "Planning iteration budget (deterministic)")->check(count_check());
  o.planner = app.add_option("--planner", f.planner, "Planner")->check(name_check(planner::planner_names()));
  o.opt = app.add_option("--opt", f.opt, "Path optimisation (every planner)")->check(name_check(planner::opt_names()));
  o.rs = app.add_option("--rs", f.rs, "Reeds-Shepp solver (ours: the default; ompl: OMPL's, the oracle)")
             ->check(name_check(planner::rs_names()));
  o.anytime = app.add_flag("--anytime", f.anytime, "Keep improving until the budget ends (default: stop at the first path)");
  o.nn = app.add_option("--nn", f.nn, "Nearest neighbour (arrt, portfolio)")->check(name_check(planner::nn_names()));
  o.node_spacing = app.add_option("--node-spacing", f.node_spacing_m, "Arc length between the new nodes of one Steer (m, arrt, portfolio)")
                       ->check(number_check(1e-3));
  o.near_radius = app.add_option("--near-radius", f.near_radius_max_m, "Cap of the RRT* near radius (m, arrt, portfolio)")
                      ->check(number_check(1e-3));
  o.nn_brute_force = app.add_flag("--nn-brute-force", f.nn_brute_force,
                                  "Reeds-Shepp nearest neighbour: solve every node, as the paper did (arrt, portfolio)");
  o.goal_bias = app.add_option("--goal-bias", f.goal_bias, "Fraction of samples drawn near the goal, [0, 1] (arrt, portfolio; 0: the paper's)")
                    ->check(CLI::Range(0.0, 1.0));
  o.goal_tree = app.add_flag("--goal-tree", f.goal_tree,
                             "Grow a second tree from the goal and join the two (arrt, portfolio; not in the paper)");
  f.arrt_only = {o.nn, o.node_spacing, o.near_radius, o.nn_brute_force, o.goal_bias, o.goal_tree};
  CLI::Option* quality_flag = app.add_flag(
      "--quality", f.quality_mode,
      std::string("Quality mode as measured in docs/planner.md (refine, charge cusps, a Hybrid A* stage, the waypoint "
                  "polish, goal bias 0.5 and the goal tree; arrt only); flags given with it override its values") +
          (mode == DefaultMode::quality ? "; the default of run with planner arrt" : ""));
  o.quality_mode = quality_flag;
  if (mode == DefaultMode::quality)
    o.paper_mode = app.add_flag("--paper-mode", f.paper_mode,
                                "Plan in the paper's mode (stop at the first path, no quality preset), as plan and the experiments do")
                       ->excludes(quality_flag);
  f.quality.clear();
  for (std::size_t i = 0; i < std::size(planner::kQualitySettings); ++i) {
    const planner::QualitySetting& s = planner::kQualitySettings[i];
    f.quality.push_back(app.add_option(s.flag, f.quality_values[i], s.help)->check(CLI::Number));
  }
  f.hybrid_only.clear();
  for (std::size_t i = 0; i < std::size(planner::kHybridSettings); ++i) {
    const planner::HybridSetting& s = planner::kHybridSettings[i];
    f.hybrid_only.push_back(app.add_option(s.flag, f.hybrid_values[i], s.help)
                                ->check(s.is_switch() ? CLI::Validator(CLI::IsMember({"true", "false"})) : CLI::Validator(CLI::Number)));
  }
}

void apply_plan_flags(const PlanFlags& f, stack::RunConfig& config, bool only_given) {
  planner::PlannerOptions& o = config.planner;
  auto use = [&](const CLI::Option* option) { return !only_given || option->count() > 0; };
  if (f.seed) config.seed = *f.seed;
  if (use(f.option.time_budget)) o.time_budget_s = f.time_budget_s;
  if (use(f.option.iterations)) o.max_iterations = f.iterations;
  if (use(f.option.planner)) o.planner = *planner::parse_planner(f.planner);  // the validators accept known names only
  if (use(f.option.opt)) o.opt = *planner::parse_opt(f.opt);
  if (use(f.option.anytime)) o.anytime = f.anytime;
  if (use(f.option.rs)) o.rs = *planner::parse_rs(f.rs);
  if (!planner::takes_arrt_settings(o.planner))
    for (const CLI::Option* option : f.arrt_only)
      if (option->count() > 0)
        throw core::InputError("command line", option->get_name(),
                               std::string("applies to --planner arrt or portfolio only, not ") + planner::to_string(o.planner));
  if (use(f.option.nn)) o.arrt.nn = *planner::parse_nn(f.nn);
  if (use(f.option.node_spacing)) o.arrt.node_spacing_m = f.node_spacing_m;
  if (use(f.option.near_radius)) o.arrt.near_radius_max_m = f.near_radius_max_m;
  if (use(f.option.nn_brute_force)) o.arrt.nn_brute_force = f.nn_brute_force;
  if (use(f.option.goal_bias)) o.arrt.goal_bias = f.goal_bias;
  if (use(f.option.goal_tree)) o.arrt.goal_tree = f.goal_tree;
  const bool quality = f.quality_mode || (!f.paper_mode && planner::quality_by_default(f.default_mode, o.planner));
  if (quality) {
    if (o.planner != planner::PlannerKind::arrt)
      throw core::InputError("command line", "--quality", std::string("applies to planner arrt only, not ") + planner::to_string(o.planner));
    const double goal_bias = o.arrt.goal_bias;
    planner::apply_quality_mode(o);
    // A flag given overrides the mode (--goal-tree can only say what the mode does already).
    if (f.option.goal_bias->count() > 0) o.arrt.goal_bias = goal_bias;
  }
  if (o.anytime && planner::takes_hybrid_settings(o.planner))
    throw core::InputError("command line", "--anytime", "Hybrid A* has no anytime mode: its first path is its answer");
  for (std::size_t i = 0; i < f.quality.size(); ++i) {
    if (f.quality[i]->count() == 0) continue;
    const planner::QualitySetting& s = planner::kQualitySettings[i];
    const std::string problem = planner::apply_setting(o, s, planner::SettingValue(std::stod(f.quality_values[i])));
    if (!problem.empty()) throw core::InputError("command line", s.flag, problem);
  }
  if (const planner::QualityConflict conflict = planner::quality_conflict(o); conflict.setting)
    throw core::InputError("command line", conflict.setting->flag, conflict.problem);
  for (std::size_t i = 0; i < f.hybrid_only.size(); ++i) {
    if (f.hybrid_only[i]->count() == 0) continue;
    const planner::HybridSetting& s = planner::kHybridSettings[i];
    if (!planner::takes_hybrid_settings(o.planner))
      throw core::InputError("command line", s.flag,
                             std::string("applies to --planner hybrid-astar or portfolio only, not ") + planner::to_string(o.planner));
    const std::string& text = f.hybrid_values[i];
    const planner::SettingValue value = s.is_switch() ? planner::SettingValue(text == "true")
                                            : planner::SettingValue(std::stod(text));  // the validator checked it is a number
    const std::string problem = planner::apply_setting(o.hybrid, s, value);
    if (!problem.empty()) throw core::InputError("command line", s.flag, problem);
  }
}

std::string PlanFlags::given_text() const {
  std::string out;
  for (const CLI::Option* o : {option.time_budget, option.iterations, option.planner, option.opt, option.rs, option.anytime, option.nn,
                               option.node_spacing, option.near_radius, option.nn_brute_force, option.goal_bias, option.goal_tree,
                               option.quality_mode}) {
    if (o->count() == 0) continue;
    out += " " + o->get_name();
    if (o != option.anytime && o != option.nn_brute_force && o != option.goal_tree && o != option.quality_mode)  // a flag has no value
      for (const auto& r : o->results()) out += " " + r;
  }
  if (option.paper_mode && option.paper_mode->count() > 0) out += " --paper-mode";
  for (const auto* group : {&quality, &hybrid_only})
    for (const CLI::Option* o : *group)
      if (o->count() > 0) out += " " + o->get_name() + " " + o->results().back();
  return out;
}

}  // namespace parkstack::app

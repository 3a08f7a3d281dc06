#include "plan_options.hpp"

#include "flag_checks.hpp"
#include "help_text.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/planner/closed_loop_budget.hpp"

namespace parkstack::app {

namespace {

// "25000 (arrt), 650000 (hybrid-astar), ...": the closed loop's budgets, from their table.
std::string closed_loop_budget_text() {
  std::string out;
  for (const auto& b : planner::kClosedLoopBudgets) {
    const std::string name = planner::to_string(b.planner);
    out += (out.empty() ? "" : ", ") + default_number(static_cast<double>(b.iterations)) + " (" + name + ")";
  }
  return out;
}

// A table row's value as --help shows it: a number, or on / off.
template <class Options>
std::string value_text(const Options& o, const planner::Setting<Options>& s) {
  const planner::SettingValue v = planner::setting_value(o, s);
  if (std::holds_alternative<bool>(v)) return std::get<bool>(v) ? "true" : "false";
  return default_number(std::get<double>(v));
}

}  // namespace

std::string mode_text(const planner::PlannerOptions& o) {
  std::string out = planner::to_string(o.planner);
  if (o.planner == planner::PlannerKind::arrt)
    out += o.refine_iterations > 0 || o.hybrid_refine_expansions > 0 || o.polish_tries > 0 ? ", quality mode" : ", paper's mode";
  if (o.max_iterations)
    return out + ", " + std::to_string(*o.max_iterations) + " iterations a stage, " + default_number(o.time_budget_s) + " s cap";
  return out + ", " + default_number(o.time_budget_s) + " s";
}

void add_plan_flags(CLI::App& app, PlanFlags& f, bool with_seed, PlanCommand command) {
  f.default_mode = command == PlanCommand::run ? DefaultMode::quality : DefaultMode::paper;
  f.closed_loop = command == PlanCommand::run;  // bench: set by its --mode (cmd_bench.cpp)
  const planner::PlannerOptions paper;         // the defaults of plan, and of bench in plan mode
  planner::PlannerOptions quality = paper;     // run's with the Accelerated RRT*
  planner::apply_quality_mode(quality);
  const std::string closed_loop_cap = default_number(planner::kClosedLoopWallClockCapS);
  auto group = [](CLI::Option* o) { return o->group(kPlannerGroup); };
  if (with_seed)
    group(app.add_option("--seed", f.seed, with_default("Seed of every random choice", "", "the scenario's seed, else 1"))
              ->check(seed_check()));
  auto& o = f.option;
  const std::string time_default =
      command == PlanCommand::plan ? default_number(paper.time_budget_s) + " (the paper's TMAX)"
      : command == PlanCommand::run ? closed_loop_cap + ", a cap over the iteration budget"
                                    : default_number(paper.time_budget_s) + "; with --mode run " + closed_loop_cap + ", a cap";
  o.time_budget = group(app.add_option("--time-budget", f.time_budget_s, with_default("Planning time budget, wall clock", "s", time_default))
                            ->check(positive_check()));
  const std::string iterations_default =
      command == PlanCommand::plan ? "none: the time budget alone"
      : command == PlanCommand::run ? "the closed loop's: " + closed_loop_budget_text()
                                    : "none; with --mode run the closed loop's: " + closed_loop_budget_text();
  o.iterations = group(app.add_option("--iterations", f.iterations,
                                      with_default("Planning iteration budget of each stage (deterministic: the same plan on any machine)",
                                                   "", iterations_default))
                           ->check(count_check()));
  o.planner = group(app.add_option("--planner", f.planner, with_default("Planner", "", planner::to_string(paper.planner)))
                        ->check(name_check(planner::planner_names())));
  o.opt = group(app.add_option("--opt", f.opt, with_default("Path optimisation (every planner)", "", planner::to_string(paper.opt)))
                    ->check(name_check(planner::opt_names())));
  o.rs = group(app.add_option("--rs", f.rs, with_default("Reeds-Shepp solver (ompl: OMPL's, the oracle)", "", planner::to_string(paper.rs)))
                   ->check(name_check(planner::rs_names())));
  o.anytime = group(app.add_flag("--anytime", f.anytime, with_default("Keep improving until the budget ends", "", "off: stop at the first path")));
  o.nn = group(app.add_option("--nn", f.nn, with_default("Nearest neighbour (arrt, portfolio)", "", planner::to_string(paper.arrt.nn)))
                   ->check(name_check(planner::nn_names())));
  o.node_spacing = group(app.add_option("--node-spacing", f.node_spacing_m,
                                        with_default("Arc length between the new nodes of one Steer (arrt, portfolio)", "m",
                                                     default_number(paper.arrt.node_spacing_m)))
                             ->check(number_check(1e-3)));
  o.near_radius = group(app.add_option("--near-radius", f.near_radius_max_m,
                                       with_default("Cap of the RRT* near radius (arrt, portfolio)", "m", default_number(paper.arrt.near_radius_max_m)))
                            ->check(number_check(1e-3)));
  o.nn_brute_force = group(app.add_flag("--nn-brute-force", f.nn_brute_force,
                                        with_default("Reeds-Shepp nearest neighbour: solve every node, as the paper did (arrt, portfolio)", "", "off")));
  const bool run = command == PlanCommand::run;
  auto arrt_default = [&](double paper_value, double quality_value) {
    return run ? default_number(quality_value) + " in the quality mode, " + default_number(paper_value) + " in the paper's"
               : default_number(paper_value);
  };
  o.goal_bias = group(app.add_option("--goal-bias", f.goal_bias,
                                     with_default("Fraction of samples drawn near the goal, [0, 1] (arrt, portfolio; 0: the paper's)", "",
                                                  arrt_default(paper.arrt.goal_bias, quality.arrt.goal_bias)))
                          ->check(CLI::Range(0.0, 1.0)));
  o.goal_tree = group(app.add_flag("--goal-tree", f.goal_tree,
                                   with_default("Grow a second tree from the goal and join the two (arrt, portfolio; not in the paper)", "",
                                                run ? "on in the quality mode, off in the paper's" : "off")));
  f.arrt_only = {o.nn, o.node_spacing, o.near_radius, o.nn_brute_force, o.goal_bias, o.goal_tree};
  CLI::Option* quality_flag = group(app.add_flag(
      "--quality", f.quality_mode,
      with_default("Quality mode as measured in docs/planner.md (refine, charge cusps, a Hybrid A* stage, the waypoint polish, "
                   "goal bias 0.5 and the goal tree; arrt only); flags given with it override its values",
                   "", run ? "on with planner arrt"
                       : command == PlanCommand::bench ? "off: the paper's mode; on with --mode run (arrt)"
                                                       : "off: the paper's mode")));
  o.quality_mode = quality_flag;
  if (run)
    o.paper_mode = group(app.add_flag("--paper-mode", f.paper_mode,
                                      "Plan in the paper's mode (stop at the first path, no quality preset), as plan does")
                             ->excludes(quality_flag));
  f.quality.clear();
  for (std::size_t i = 0; i < std::size(planner::kQualitySettings); ++i) {
    const planner::QualitySetting& s = planner::kQualitySettings[i];
    const std::string shown = run ? value_text(quality, s) + " in the quality mode, " + value_text(paper, s) + " in the paper's"
                              : command == PlanCommand::bench
                                  ? value_text(paper, s) + "; " + value_text(quality, s) + " with --quality or --mode run (arrt)"
                                  : value_text(paper, s) + "; " + value_text(quality, s) + " with --quality";
    f.quality.push_back(group(app.add_option(s.flag, f.quality_values[i], with_default(s.help, "", shown))
                                  ->check(CLI::Number)->type_name(s.is_whole() ? "INT" : "NUMBER")));
  }
  f.hybrid_only.clear();
  for (std::size_t i = 0; i < std::size(planner::kHybridSettings); ++i) {
    const planner::HybridSetting& s = planner::kHybridSettings[i];
    f.hybrid_only.push_back(group(app.add_option(s.flag, f.hybrid_values[i], with_default(s.help, "", value_text(paper.hybrid, s)))
                                      ->check(s.is_switch() ? CLI::Validator(CLI::IsMember({"true", "false"})) : CLI::Validator(CLI::Number))
                                      ->type_name(s.is_switch() ? "true|false" : s.is_whole() ? "INT" : "NUMBER")));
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
  if (f.closed_loop && (!only_given || f.option.planner->count() > 0))
    planner::apply_closed_loop_budget(o, f.option.iterations->count() > 0, f.option.time_budget->count() > 0);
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

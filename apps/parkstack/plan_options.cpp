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

// A value as --help shows it: a number as defaults are shown, a switch as on / off.
std::string shown(const planner::PlannerSetting& row, const planner::SettingValue& v) {
  if (const double* d = std::get_if<double>(&v)) return default_number(*d);
  if (const bool* b = std::get_if<bool>(&v)) return row.flag_takes_word ? (*b ? "true" : "false") : (*b ? "on" : "off");
  return planner::value_text(v);
}

// The default of a row for the command: the paper's, and the quality mode's where they differ;
// the budgets as the closed loop sets them.
std::string default_text(const planner::PlannerSetting& row, PlanCommand command) {
  const planner::PlannerOptions paper;  // the defaults of plan, and of bench in plan mode
  planner::PlannerOptions quality = paper;
  planner::apply_quality_mode(quality);
  const std::string cap = default_number(planner::kClosedLoopWallClockCapS);
  if (row.key == "time_budget_s")
    return command == PlanCommand::plan ? default_number(paper.time_budget_s) + " (the paper's TMAX)"
           : command == PlanCommand::run ? cap + ", a cap over the iteration budget"
                                         : default_number(paper.time_budget_s) + "; with --mode run " + cap + ", a cap";
  if (row.key == "max_iterations")
    return command == PlanCommand::plan ? "none: the time budget alone"
           : command == PlanCommand::run ? "the closed loop's: " + closed_loop_budget_text()
                                         : "none; with --mode run the closed loop's: " + closed_loop_budget_text();
  const std::string p = shown(row, row.get(paper));
  const std::string q = shown(row, row.get(quality));
  if (p == q) return p;
  switch (command) {
    case PlanCommand::run: return q + " in the quality mode, " + p + " in the paper's";
    case PlanCommand::bench: return p + "; " + q + " with --quality or --mode run (arrt)";
    case PlanCommand::plan: break;
  }
  return p + "; " + q + " with --quality";
}

// "Nearest neighbour, one of ... (arrt, portfolio)": the row's doc, range and planners.
std::string doc_text(const planner::PlannerSetting& row) {
  std::string doc = row.doc;
  if (row.type != planner::SettingType::toggle && row.type != planner::SettingType::name) doc += ", " + planner::range_text(row);
  if (!planner::applies_to_every_planner(row)) doc += " (" + planner::applies_text(row) + ")";
  return doc;
}

// The form of a value, checked as it is typed; its range and planner are apply_settings' to judge.
CLI::Validator form_check(const planner::PlannerSetting& row) {
  if (row.type == planner::SettingType::name) return name_check(row.names).description("");
  const std::string key = row.key;
  return CLI::Validator(
      [key](std::string& text) -> std::string {
        const planner::PlannerSetting* r = planner::find_planner_setting(key);
        if (!r || planner::value_of_text(*r, text)) return "";
        return "'" + text + "' is not " +
               (r->type == planner::SettingType::toggle ? "true or false"
                : r->type == planner::SettingType::count ? "a number or none"
                                                         : "a number");
      },
      "");
}

// How --help names a value: NUMBER, INT, true|false, or the names.
std::string type_name(const planner::PlannerSetting& row) {
  switch (row.type) {
    case planner::SettingType::number: return "NUMBER";
    case planner::SettingType::whole: return "INT";
    case planner::SettingType::count: return "INT|none";
    case planner::SettingType::toggle: return "true|false";
    case planner::SettingType::name: return planner::range_text(row);
  }
  return "";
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

std::string flag_of(const std::string& key) {
  if (key == "quality") return "--quality";
  const planner::PlannerSetting* row = planner::find_planner_setting(key);
  return row ? row->flag : key;
}

void add_plan_flags(CLI::App& app, PlanFlags& f, bool with_seed, PlanCommand command) {
  f.command = command;
  auto group = [](CLI::Option* o) { return o->group(kPlannerGroup); };
  if (with_seed)
    group(app.add_option("--seed", f.seed, with_default("Seed of every random choice", "", "the scenario's seed, else 1"))
              ->check(seed_check()));
  f.rows.clear();
  for (const planner::PlannerSetting& row : planner::planner_settings()) {
    PlanFlags::RowFlags flags{row.key};
    const std::string help = with_default(doc_text(row), row.unit, default_text(row, command));
    if (row.type == planner::SettingType::toggle && !row.flag_takes_word) {
      // Two flags, each saying what it does, as the closed loop's switches.
      flags.on = group(app.add_flag(row.flag)->description(help));
      flags.off = group(app.add_flag("--no-" + row.flag.substr(2))->description("turn " + row.flag + " off"));
    } else {
      flags.value = group(app.add_option(row.flag, help)->check(form_check(row))->type_name(type_name(row)));
    }
    f.rows.push_back(flags);
  }
  const bool run = command == PlanCommand::run;
  CLI::Option* quality = group(app.add_flag("--quality")->description(
      with_default("Quality mode as measured in docs/planner.md (refine, charge cusps, a Hybrid A* stage, the waypoint polish, "
                   "goal bias 0.5 and the goal tree; arrt only); flags given with it override its values",
                   "", run ? "on with planner arrt"
                       : command == PlanCommand::bench ? "off: the paper's mode; on with --mode run (arrt)"
                                                       : "off: the paper's mode")));
  f.quality = quality;
  f.paper_mode = group(app.add_flag("--paper-mode")
                           ->description(run ? "Plan in the paper's mode (stop at the first path, no quality preset), as plan does"
                                             : "Plan in the paper's mode (the default here; with bench --mode run, not the quality mode)")
                           ->excludes(quality));
}

std::vector<planner::GivenSetting> PlanFlags::given() const {
  std::vector<planner::GivenSetting> out;
  if (quality && quality->count() > 0) out.push_back({"quality", true});
  if (paper_mode && paper_mode->count() > 0) out.push_back({"quality", false});
  for (const RowFlags& r : rows) {
    const planner::PlannerSetting* row = planner::find_planner_setting(r.key);
    if (!row) continue;
    if (r.value && r.value->count() > 0)
      out.push_back({r.key, *planner::value_of_text(*row, r.value->results().back())});  // the form check took it
    else if (r.on && r.on->count() > 0)
      out.push_back({r.key, true});
    else if (r.off && r.off->count() > 0)
      out.push_back({r.key, false});
  }
  return out;
}

void apply_plan_flags(const PlanFlags& f, stack::RunConfig& config) {
  if (f.seed) config.seed = *f.seed;
  planner::SettingsRequest request;
  request.given = f.given();
  const bool run = f.command == PlanCommand::run;
  request.default_mode = run ? planner::DefaultMode::quality : planner::DefaultMode::paper;
  request.closed_loop = run;
  if (const planner::SettingProblem p = planner::apply_settings(config.planner, request, "--planner"))
    throw core::InputError("command line", flag_of(p.key), p.problem);
}

}  // namespace parkstack::app

// `parkstack._parkstack`: the pipeline (stack::run, stack::execute,
// planner::plan) for Python. Results cross as the same JSON texts the CLI
// writes (plan.json, verdict.json), so that Python and the CLI cannot drift
// apart, and paths and traces as numpy arrays in the scenario file's own
// coordinates. The Python package (python/parkstack/__init__.py) wraps them.
// A closed-loop result also keeps its C++ value (a Run), from which report()
// writes the HTML report the CLI's `run --report` writes. The GIL is released
// while planning, driving and rendering.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "parkstack/core/error.hpp"
#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/report/run_report.hpp"
#include "parkstack/runner/experiment.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/parameters.hpp"
#include "parkstack/stack/provenance.hpp"
#include "parkstack/stack/run.hpp"
#include "parkstack/stack/setup.hpp"

namespace py = pybind11;
using namespace parkstack;

namespace {

// A scenario with the configuration its file implies, and where it came from.
struct PyScenario {
  stack::Setup setup;
  stack::FileIdentity identity;
};

// A closed-loop run as report() draws it: what ran, how, and where it came from.
struct PyRun {
  core::Scenario scenario;
  stack::RunResult result;
  stack::RunConfig config;
  stack::Provenance provenance;
  stack::PlanFile external;  // the path execute() was given
};

// plan() plans as `parkstack plan` does, run() and execute() (closed-loop runs) as
// `parkstack run` does: runner::apply_configuration's Mode::run (the quality mode
// unless the options say "quality", and the closed loop's deterministic budget).
using runner::Mode;

// The configuration in force: the scenario's, then the options (a JSON
// configuration object, as in an experiment file), then the seed.
stack::RunConfig config_of(const PyScenario& s, const std::string& options_json, const std::string& where,
                           std::optional<std::uint64_t> seed, Mode mode) {
  const runner::Configuration options = runner::parse_configuration(options_json, where);
  stack::RunConfig config = s.setup.config;
  runner::apply_configuration(options, config, mode);
  if (seed) config.seed = *seed;
  return config;
}

// Columns x, y, heading, direction (+1 / -1), curvature (1/m).
py::array_t<double> path_array(const core::Path& path, const core::Scenario& s) {
  py::array_t<double> out({static_cast<py::ssize_t>(path.points.size()), py::ssize_t{5}});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const auto& p = path.points[static_cast<std::size_t>(i)];
    a(i, 0) = p.pose.x + s.origin_offset.x();
    a(i, 1) = p.pose.y + s.origin_offset.y();
    a(i, 2) = p.pose.heading;
    a(i, 3) = static_cast<double>(static_cast<int>(p.direction));
    a(i, 4) = p.curvature;
  }
  return out;
}

// Columns as trace.csv's (stack::kTraceHeader).
py::array_t<double> trace_array(const core::Trace& trace, const core::Scenario& s) {
  constexpr auto columns = static_cast<py::ssize_t>(stack::kTraceColumnCount);
  py::array_t<double> out({static_cast<py::ssize_t>(trace.rows.size()), columns});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const stack::TraceValues row = stack::trace_values(trace.rows[static_cast<std::size_t>(i)], s);
    for (py::ssize_t c = 0; c < columns; ++c) a(i, c) = row[static_cast<std::size_t>(c)];
  }
  return out;
}

py::tuple pose_tuple(const core::Pose& p, const core::Scenario& s) {
  return py::make_tuple(p.x + s.origin_offset.x(), p.y + s.origin_offset.y(), p.heading);
}

// Why a plan has no path ("" when it has one), as `parkstack plan` says it.
std::string failure_of(const planner::PlanResult& r, const planner::PlannerOptions& options) {
  return r.status == planner::PlanStatus::found ? std::string() : planner::failure_reason(r, options);
}

py::dict plan(const PyScenario& s, const std::string& options_json, std::optional<std::uint64_t> seed, bool tree) {
  stack::RunConfig config = config_of(s, options_json, "parkstack.plan()", seed, Mode::plan);
  config.planner.record_tree = tree;
  stack::Provenance provenance = stack::collect_provenance(s.identity);
  const planner::PlannerOptions options = stack::planner_options(config);
  planner::PlanResult r;
  {
    py::gil_scoped_release unlocked;
    r = planner::plan(s.setup.scenario, options);
  }
  provenance.wall_time_s = r.stats.elapsed_s;
  py::dict out;
  out["plan_json"] = stack::plan_json(r, config, s.setup.scenario, provenance);
  out["path"] = path_array(r.path, s.setup.scenario);
  out["path_before_opt"] = path_array(r.path_before_opt, s.setup.scenario);
  out["failure"] = failure_of(r, options);
  return out;
}

py::dict judged(stack::RunResult r, const stack::RunConfig& config, const PyScenario& s, stack::Provenance provenance,
                const std::string& entry, stack::PlanFile external = {}) {
  provenance.wall_time_s = r.wall_time_s;
  provenance.command_line = entry + " from Python";
  const core::Scenario& scenario = s.setup.scenario;
  py::dict out;
  out["verdict_json"] = stack::verdict_json(r, config, scenario, provenance);
  out["trace"] = trace_array(r.driven() ? r.execution->trace : core::Trace{}, scenario);
  if (r.plan) {
    out["plan_json"] = stack::plan_json(*r.plan, config, scenario, provenance);
    out["path"] = path_array(r.plan->path, scenario);
    out["path_before_opt"] = path_array(r.plan->path_before_opt, scenario);
    out["failure"] = failure_of(*r.plan, stack::planner_options(config));
  }
  out["run"] = std::make_shared<PyRun>(PyRun{scenario, std::move(r), config, std::move(provenance), std::move(external)});
  return out;
}

// The run's HTML report into dir, as `parkstack run --report dir` writes it.
std::string write_report(const PyRun& run, const std::string& dir, int width, int height, double fps, double playback_speed,
                   bool grid, const std::string& backend) {
  const std::string where = "parkstack.report()";
  const std::optional<render::Backend> gl = render::parse_backend(backend);
  if (!gl) throw core::InputError(where, "backend", "must be osmesa or egl, got '" + backend + "'");
  const report::MediaOptions media{*gl, width, height, fps, playback_speed, grid};
  report::check_media_options(media, where, [](const std::string& name) { return name; });
  py::gil_scoped_release unlocked;
  const report::RunFiles files = report::run_files(run.result, run.config, run.scenario, run.provenance);
  report::write_report({run.scenario, run.result, run.external}, {run.provenance, run.config, files}, dir, media);
  return dir + "/index.html";
}

py::dict run(const PyScenario& s, const std::string& options_json, std::optional<std::uint64_t> seed, bool tree) {
  stack::RunConfig config = config_of(s, options_json, "parkstack.run()", seed, Mode::run);
  config.planner.record_tree = tree;  // for report() to draw
  const stack::Provenance provenance = stack::collect_provenance(s.identity);
  stack::RunResult r;
  {
    py::gil_scoped_release unlocked;
    r = stack::run(s.setup.scenario, config);
  }
  return judged(std::move(r), config, s, provenance, "parkstack.run()");
}

py::dict execute(const PyScenario& s, py::array_t<double, py::array::c_style | py::array::forcecast> poses,
                 const std::string& options_json, std::optional<std::uint64_t> seed, bool strict) {
  const std::string where = "parkstack.execute()";
  if (poses.ndim() != 2 || poses.shape(1) < 3 || poses.shape(1) > 5 || poses.shape(0) == 0)
    throw core::InputError(where, "path", "must be an array of shape (N, 3), (N, 4) or (N, 5): x, y, heading[, direction[, curvature]], N >= 1");
  const stack::RunConfig config = config_of(s, options_json, where, seed, Mode::run);
  std::vector<core::Pose> list;
  std::vector<double> directions;
  const auto a = poses.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    list.push_back({a(i, 0), a(i, 1), a(i, 2)});
    if (a.shape(1) >= 4) directions.push_back(a(i, 3));
  }
  core::Path path = stack::path_from_poses(list, directions, s.setup.scenario, where, "path row ");
  // A plan's own curvatures (a PlanResult's path), as `run --plan plan.json` uses them.
  if (a.shape(1) == 5)
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      if (!std::isfinite(a(i, 4))) throw core::InputError(where, "path row " + std::to_string(i), "curvature must be a finite number");
      path.points[static_cast<std::size_t>(i)].curvature = a(i, 4);
    }
  const stack::Provenance provenance = stack::collect_provenance(s.identity);
  stack::RunResult r;
  {
    py::gil_scoped_release unlocked;
    r = stack::execute(s.setup.scenario, path, config, {strict});
  }
  stack::PlanFile external;
  external.path = std::move(path);
  return judged(std::move(r), config, s, provenance, "parkstack.execute()", std::move(external));
}

// The same scenario from another init to another goal (file coordinates, as init and
// goal read): e.g. to search between two poses of a trace. The source says so.
PyScenario with_poses(const PyScenario& s, const py::tuple& init, const py::tuple& goal) {
  const auto pose = [&](const py::tuple& t, const char* name) {
    if (t.size() != 3) throw core::InputError("Scenario.with_poses()", name, "(x, y, heading) expected");
    const double x = t[0].cast<double>(), y = t[1].cast<double>(), heading = t[2].cast<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(heading))
      throw core::InputError("Scenario.with_poses()", name, "not a finite pose");
    return core::Pose{x - s.setup.scenario.origin_offset.x(), y - s.setup.scenario.origin_offset.y(), heading};
  };
  PyScenario out = s;
  out.setup.scenario.init = pose(init, "init");
  out.setup.scenario.goal = pose(goal, "goal");
  out.identity.path += " (init and goal replaced)";
  return out;
}

}  // namespace

PYBIND11_MODULE(_parkstack, m) {
  m.doc() = "parkstack's pipeline; use the `parkstack` package, which wraps this module";
  py::register_exception<core::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<core::EnvironmentError>(m, "EnvironmentError", PyExc_RuntimeError);

  py::class_<PyScenario>(m, "Scenario")
      .def_property_readonly("name", [](const PyScenario& s) { return s.setup.scenario.name; })
      .def_property_readonly("source", [](const PyScenario& s) { return s.identity.path; })
      .def_property_readonly("sha256", [](const PyScenario& s) { return s.identity.sha256; })
      .def_property_readonly("seed", [](const PyScenario& s) { return s.setup.config.seed; })
      .def_property_readonly("init", [](const PyScenario& s) { return pose_tuple(s.setup.scenario.init, s.setup.scenario); })
      .def_property_readonly("goal", [](const PyScenario& s) { return pose_tuple(s.setup.scenario.goal, s.setup.scenario); })
      .def("config_json", [](const PyScenario& s) { return stack::config_json_text(s.setup.config, s.setup.scenario); })
      .def("with_poses", &with_poses, py::arg("init"), py::arg("goal"));

  m.def("load_scenario", [](const std::string& file) {
    return PyScenario{stack::load_setup(file), stack::identify_file(file)};
  });
  m.def("parse_scenario", [](const std::string& json_text, const std::string& where) {
    return PyScenario{stack::parse_setup(json_text, where), {where, stack::sha256_hex(json_text)}};
  });
  py::class_<PyRun, std::shared_ptr<PyRun>>(m, "Run");  // opaque: report() draws it
  m.def("report", &write_report, py::arg("run"), py::arg("dir"), py::arg("width"), py::arg("height"), py::arg("fps"),
        py::arg("playback_speed"), py::arg("grid"), py::arg("backend"));
  m.def("plan", &plan, py::arg("scenario"), py::arg("options_json"), py::arg("seed"), py::arg("tree"));
  m.def("run", &run, py::arg("scenario"), py::arg("options_json"), py::arg("seed"), py::arg("tree"));
  m.def("execute", &execute, py::arg("scenario"), py::arg("poses"), py::arg("options_json"), py::arg("seed"),
        py::arg("strict"));
  m.def("parameter_sections", [] {
    py::dict out;  // key -> section, from the one parameter table
    for (const stack::Parameter& p : stack::parameters()) out[py::str(std::string(p.key))] = std::string(p.section);
    return out;
  });
  m.def("planner_settings", [] {
    py::list out;  // the planner's keywords, from the one planner settings table
    const planner::PlannerOptions defaults;
    for (const planner::PlannerSetting& r : planner::planner_settings()) {
      py::dict row;
      row["key"] = r.key;
      row["doc"] = r.doc;
      row["unit"] = r.unit;
      const char* types[] = {"number", "whole", "count", "toggle", "name"};
      row["type"] = types[static_cast<int>(r.type)];
      row["range"] = planner::range_text(r);
      row["applies_to"] = planner::applies_text(r);
      row["default"] = planner::value_text(r.get(defaults));
      out.append(row);
    }
    return out;
  });
  m.def("version", &stack::version_text);
  m.attr("trace_columns") = std::string(stack::kTraceHeader);
}

#pragma once
// The HTML report of a run (report/index.html): the verdict and its reasons
// first, why a failed run failed (the tree grown, the point of contact zoomed),
// the video, the scenario / plan / final pictures, the time-series plots, the
// metrics, the provenance, and links to plan.json, trace.csv and verdict.json,
// all in the report's folder: self-contained, no network.
#include <string>

#include "parkstack/report/run_pictures.hpp"
#include "parkstack/stack/provenance.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::report {

/// The run's files as text; "" for one the run did not make (no plan.json from a plan file, no trace undriven).
struct RunFiles {
  std::string plan_json, trace_csv, agents_csv, verdict_json;
};

struct ReportContext {
  const stack::Provenance& provenance;
  const stack::RunConfig& config;
  const RunFiles& files;
};

/// The files of a run as text: plan.json when it planned, trace.csv when it drove, verdict.json.
RunFiles run_files(const stack::RunResult& result, const stack::RunConfig& config, const core::Scenario& scenario,
                   const stack::Provenance& provenance);

/// plan.json, trace.csv and verdict.json into dir, those the run made.
void write_run_files(const RunFiles& files, const std::string& dir);

void write_report(const RunPictures& run, const ReportContext& context, const std::string& dir, const MediaOptions& o);

}  // namespace parkstack::report

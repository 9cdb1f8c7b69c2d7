// `run` and `compare` as typed calls: a scenario (once, or once per case) into an output
// folder that a failure or an interrupt leaves as it was.
//
//   request → load every run, build its loops, check the render options   (bad input
//     stops here: InputError or ScenarioError, nothing written)
//   → OUT (app/output_folder.h) → write_run per run (app/run.h) → OUT/comparison.*
//     (compare) → OUT/render (with render) → committed → the typed result
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/listener.h"
#include "app/render_request.h"
#include "app/run.h"
#include "render/render.h"

namespace sliderlab::app {

// What run and compare share.
struct RunsRequest {
  std::filesystem::path scenario;                 // SCENARIO.ini
  std::vector<std::string> keys = {};             // "--section.key=value", for every run
  std::optional<std::filesystem::path> out = {};  // else out/<scenario.name><suffix>
  bool plot = true;                               // gnuplot figures (with gnuplot on PATH)
  long trace_every = 1;                           // trace.csv keeps every N-th row (and the last)
  // frames and an mp4 in OUT/render (options.out_dir is set by the call)
  std::optional<render::RenderOptions> render = {};
  bool quiet_render = false;  // the renderer's "rendered N frames" line is not kept
};

struct RunsResult {
  std::filesystem::path out;
  std::vector<Run> runs;      // in the order they ran, each with its folder and metrics
  std::string markdown;       // compare: OUT/comparison.md
  RenderOutcome render = {};  // with render: what the renderer said
  bool diverged() const { return any_diverged(runs); }
};

// sliderlab run: OUT/trace.csv, metrics.json, scenario.ini, plot.png.
RunsResult run(const RunsRequest& request, Listener& listener = silent());

struct CompareRequest : RunsRequest {
  // the cases, by name: the file's [case NAME] sections, else the built-in ones; none
  // given: the file's own, else no_friction, uncompensated, compensated
  std::optional<std::vector<std::string>> cases = {};
};

// sliderlab compare: OUT/<case>/ (a run folder each), comparison.csv, .md and .png.
RunsResult compare(const CompareRequest& request, Listener& listener = silent());

}  // namespace sliderlab::app

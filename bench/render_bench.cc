// Frames per second of `render_lanes` at 1280x720, 30 fps, three lanes of a 10 s run sampled
// at 1 kHz: render only, render + PNG, render + ffmpeg (H.264), and both (the default).
// The fps counter is wall-clock: writers run on other threads and in ffmpeg.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "render/ffmpeg_pipe.h"
#include "render/render.h"

namespace {

using sliderlab::render::Lane;
using sliderlab::render::RenderOptions;

// A damped step response with friction and a converging estimate: busy enough to be fair.
sliderlab::sim::Trace bench_trace(double duration, double gain, double friction) {
  sliderlab::sim::Trace trace;
  const double dt = 1e-3;
  for (int k = 0; k * dt <= duration + 1e-12; ++k) {
    sliderlab::sim::TraceRow row;
    row.t = k * dt;
    row.r_p = 0.5 * (1 + std::sin(0.6 * row.t - 1.5));
    row.p = gain * 0.5 * (1 + std::sin(0.6 * (row.t - 0.3) - 1.5));
    row.v = gain * 0.3 * std::cos(0.6 * (row.t - 0.3) - 1.5);
    row.u = 30 * (row.r_p - row.p) + 2 * std::sin(9 * row.t);
    row.u_delayed = 30 * (row.r_p - row.p);
    row.F = friction * (row.v > 0 ? 6 : -6);
    row.F_hat = friction * 5.5 * std::tanh(row.v / 0.02);
    trace.rows.push_back(row);
  }
  return trace;
}

void BM_render(benchmark::State& state, bool png, bool video) {
  if (video && !sliderlab::util::find_program("ffmpeg")) {
    state.SkipWithError("ffmpeg is not on PATH");
    return;
  }
  const std::vector<Lane> lanes = {{"no_friction", bench_trace(10, 1.0, 0)},
                                   {"uncompensated", bench_trace(10, 0.9, 1)},
                                   {"compensated", bench_trace(10, 0.98, 1)}};
  RenderOptions options;
  options.width = 1280;
  options.height = 720;
  options.fps = 30;
  options.png = png;
  options.video = video;
  options.out_dir = std::filesystem::temp_directory_path() /
                    ("sliderlab_render_bench_" + std::to_string(::getpid()));
  int64_t frames = 0;
  for (auto _ : state) frames += sliderlab::render::render_lanes(lanes, options).frames;
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(options.out_dir);
}

BENCHMARK_CAPTURE(BM_render, render_only, false, false)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_render, render_png, true, false)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_render, render_ffmpeg, false, true)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_render, render_png_ffmpeg, true, true)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

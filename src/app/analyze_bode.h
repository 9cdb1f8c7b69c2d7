// The Bode diagrams `sliderlab analyze` writes: for each loop L, |L| and arg L with the
// sensitivity |S| = |1/(1 + L)| and the complementary sensitivity |T| = |L/(1 + L)|, as
// python-control's bode_plot and gangof4 show them, with the gain and phase margins marked.
//
//   OUT/bode_<loop>.csv   omega,L_dB,phase_deg,S_dB,T_dB   (rad/s, dB, deg, dB, dB)
//   OUT/margins.csv       one row per loop: the margins the plot marks (margins.h)
//   OUT/bode.png          |L|, |S|, |T| above arg L, one column per loop
//
// The band is control::bode_band of the loop's margins; the crossover frequencies are rows
// of the CSV, so the curves pass exactly through the marked points.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "control/stability_verdict.h"

namespace sliderlab::app {

struct BodeLoop {
  std::string name;  // the loop's name, e.g. "velocity"
  control::Margins margins;
  std::vector<control::BodePoint> points;
};
BodeLoop bode_loop(const control::LoopAnalysis& analysis);

// header "omega,L_dB,phase_deg,S_dB,T_dB", shortest round-trip numbers
std::string bode_csv(const BodeLoop& loop);
// header "loop,gain_margin,gain_margin_dB,phase_crossover_omega,phase_margin_deg,
// gain_crossover_omega,delay_margin"; a margin without its crossover is inf, its omega nan
std::string margins_csv(const std::vector<BodeLoop>& loops);
// The gnuplot commands of bode.png, csvs[i] holding bode_csv(loops[i]). The marks: "GM
// <20 log10 gain_margin> dB" at the phase crossover, "PM <phase margin> deg" at the gain
// crossover (4 significant digits), each an arrow between the curve and 0 dB or -180 deg.
std::string bode_script(const std::vector<BodeLoop>& loops,
                        const std::vector<std::filesystem::path>& csvs, const std::string& title);
// writes bode_script as png; throws std::runtime_error when gnuplot fails
void plot_bode(const std::vector<BodeLoop>& loops, const std::vector<std::filesystem::path>& csvs,
               const std::string& title, const std::filesystem::path& png);

}  // namespace sliderlab::app

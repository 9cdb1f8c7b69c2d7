// Friction curves as CSV files, for plots and for identification tools:
//
//   steady-state curve   header "v,F"   (m/s, N)   one row per speed
//   pre-sliding loop     header "x,F"   (m, N)     one row per tick
//
// Numbers in shortest round-trip form, so reading the file back gives the computed doubles;
// written under a temporary name and renamed into place, so no reader sees half a file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "friction/curve.h"

namespace sliderlab::report {

std::string curve_csv(const std::vector<friction::CurvePoint>& curve);
std::string hysteresis_csv(const std::vector<friction::HysteresisPoint>& loop);

// Throw std::runtime_error naming the path on failure, leaving nothing under it.
void write_curve_csv(const std::filesystem::path& path,
                     const std::vector<friction::CurvePoint>& curve);
void write_hysteresis_csv(const std::filesystem::path& path,
                          const std::vector<friction::HysteresisPoint>& loop);

}  // namespace sliderlab::report

// Fuzzes report::read_trace_csv through a file, as the render and compare commands read a
// trace. It may refuse a file only with std::runtime_error; an accepted trace has rows
// whose times increase and whose cells are finite. Anything else is a finding.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "report/trace.h"

namespace {

const std::filesystem::path& input_path() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("sliderlab_trace_fuzz_" + std::to_string(::getpid()) + ".csv");
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::FILE* file = std::fopen(input_path().c_str(), "wb");
    if (!file) __builtin_trap();
    if (size && std::fwrite(data, 1, size, file) != size) __builtin_trap();
    std::fclose(file);
  }
  try {
    const sliderlab::sim::Trace trace = sliderlab::report::read_trace_csv(input_path());
    if (trace.rows.empty()) __builtin_trap();
    for (std::size_t k = 1; k < trace.rows.size(); ++k)
      if (!(trace.rows[k].t > trace.rows[k - 1].t)) __builtin_trap();
    for (const auto& row : trace.rows)
      if (!std::isfinite(row.v) || !std::isfinite(row.F_comp)) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  std::filesystem::remove(input_path());
  return 0;
}

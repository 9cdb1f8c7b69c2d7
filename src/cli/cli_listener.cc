#include "cli/cli_listener.h"

#include <iostream>

#include "cli/runs.h"

namespace sliderlab::cli {

void CliListener::warning(const std::string& line) {
  if (warnings_) std::cerr << line << "\n";
}

void CliListener::started(const std::string& task, std::size_t total, const std::string& unit,
                          std::size_t done) {
  progress_.emplace(task, total, unit, util::ProgressOptions{.quiet = quiet_}, done);
}

void CliListener::advanced(std::size_t items, std::size_t diverged) {
  if (progress_) progress_->advance(items, diverged);
}

void CliListener::waiting() {
  if (progress_) progress_->update();
}

void CliListener::finished() {
  if (progress_) progress_->finish();
}

void CliListener::run_written(const app::Run& run) {
  if (summaries_ && !quiet_) print_summary(run);
}

}  // namespace sliderlab::cli

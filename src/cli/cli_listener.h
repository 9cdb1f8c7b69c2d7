// The command line's listener of the application layer: warnings on stderr (even with
// --quiet), a progress line on stderr unless quiet, and, for compare, each case's summary
// on stdout as it is written.
#pragma once

#include <optional>
#include <string>

#include "app/listener.h"
#include "util/progress.h"

namespace sliderlab::cli {

class CliListener : public app::Listener {
 public:
  // summaries: each written run's summary (compare); warnings: shown even when quiet
  explicit CliListener(bool quiet, bool summaries = false, bool warnings = true)
      : quiet_(quiet), summaries_(summaries), warnings_(warnings) {}
  void warning(const std::string& line) override;
  void started(const std::string& task, std::size_t total, const std::string& unit,
               std::size_t done) override;
  void advanced(std::size_t items, std::size_t diverged) override;
  void waiting() override;
  void finished() override;
  void run_written(const app::Run& run) override;

 private:
  bool quiet_;
  bool summaries_;
  bool warnings_;
  std::optional<util::Progress> progress_;
};

}  // namespace sliderlab::cli

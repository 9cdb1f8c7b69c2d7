// Rows to disk in point order while points finish in any order:
//
//   (sequence number, row) from any worker → ReorderBuffer → rows in sequence order
//     → RowWriter: one write(2) per row onto OUT/sweep.csv.partial, so a row is on its way
//       to disk before the next point is reported; a kill leaves whole rows and at most one
//       torn last line (resume.h drops it)
//     → finish(): fsync, then rename to the final name (a reader never sees a partial
//       file under it)
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace sliderlab::sweep {

// Holds rows that finished ahead of their turn; releases them in sequence order.
template <typename Row>
class ReorderBuffer {
 public:
  explicit ReorderBuffer(std::size_t first = 0) : next_(first) {}
  void add(std::size_t sequence, Row row) { waiting_.emplace(sequence, std::move(row)); }
  // the next row in order, once it has arrived
  std::optional<Row> pop() {
    const auto at = waiting_.find(next_);
    if (at == waiting_.end()) return std::nullopt;
    Row row = std::move(at->second);
    waiting_.erase(at);
    ++next_;
    return row;
  }
  std::size_t next() const { return next_; }
  bool ready() const { return waiting_.count(next_) > 0; }
  std::size_t waiting() const { return waiting_.size(); }

 private:
  std::size_t next_;
  std::map<std::size_t, Row> waiting_;
};

class RowWriter {
 public:
  // Opens partial for appending, creating it with header when it does not exist or is
  // empty. Throws std::runtime_error naming the file.
  RowWriter(std::filesystem::path partial, const std::string& header);
  ~RowWriter();
  RowWriter(const RowWriter&) = delete;
  RowWriter& operator=(const RowWriter&) = delete;

  // Appends the whole line (ending in '\n'); throws std::runtime_error on a failed write.
  void append(const std::string& line);
  // Syncs, closes and renames the partial file onto target.
  void finish(const std::filesystem::path& target);

 private:
  std::filesystem::path partial_;
  int fd_ = -1;
};

}  // namespace sliderlab::sweep

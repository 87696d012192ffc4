// What an algorithm records of its stages when Options::stages asks. Algorithms get a
// StageRecorder pointer that is null when stages are off, so then nothing is computed or
// kept; each stage is recorded over the DelaunayGraph's vertex ids (and its frame), and the
// registry maps it to caller indices and coordinates with the result.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

class StageRecorder {
 public:
  void record(std::string id, std::string caption, std::vector<Edge> edges,
              std::vector<Circle> circles = {}, std::vector<Point> points = {}) {
    stages_.push_back({std::move(id), std::move(caption), std::move(edges), std::move(circles),
                       std::move(points)});
  }
  std::size_t size() const { return stages_.size(); }
  std::vector<Stage>& stages() { return stages_; }

 private:
  std::vector<Stage> stages_;
};

// A parameter or count for a caption, in at most four significant digits ("1.8", "0.25").
inline std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// Snapshots of a long loop at a few evenly spaced steps, never one per iteration: the
// loop's length is known beforehand (measured on a copy of its input), and step() says
// when a snapshot is due, at most kParts - 1 times.
class LoopSnapshots {
 public:
  static constexpr std::size_t kParts = 4;
  explicit LoopSnapshots(std::size_t total) : total_(total) {}
  // Counts one iteration; true when it ends one of the first kParts - 1 parts.
  bool step() {
    ++done_;
    while (next_ < kParts && next_ * total_ / kParts < done_) ++next_;
    if (next_ < kParts && next_ * total_ / kParts == done_) {
      ++next_;
      return done_ < total_;
    }
    return false;
  }
  std::size_t done() const { return done_; }
  std::size_t total() const { return total_; }

 private:
  std::size_t total_, done_ = 0, next_ = 1;
};

}  // namespace recurve

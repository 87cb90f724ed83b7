#pragma once

#include <chrono>
#include <iosfwd>
#include <string>

namespace mien::cli {

// One line of progress for long work on a terminal, redrawn in place at most ten times a second:
//   rendering [#########.........]  45%  135/300  2.1x real time  ETA 0:03
// Silent when the stream is not a terminal, so logs and pipes get only the verb's summary.
class ProgressBar {
  public:
    // `seconds_per_item`: how much of the performance one item is (1/fps for frames), for the
    // real-time ratio; 0 leaves the ratio out.
    ProgressBar(std::ostream& out, bool terminal, int total, std::string label,
                double seconds_per_item = 0.0);
    void update(int done);
    // Wipes the line so that what follows starts on a clean one.
    void clear();

  private:
    std::ostream& out_;
    bool terminal_;
    int total_;
    std::string label_;
    double seconds_per_item_;
    std::chrono::steady_clock::time_point started_, last_draw_{};
    bool drawn_ = false;
};

}  // namespace mien::cli

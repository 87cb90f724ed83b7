#include "cli/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace mien::cli {

ProgressBar::ProgressBar(std::ostream& out, bool terminal, int total, std::string label,
                         double seconds_per_item)
    : out_(out),
      terminal_(terminal),
      total_(std::max(total, 1)),
      label_(std::move(label)),
      seconds_per_item_(seconds_per_item),
      started_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int done) {
    if (!terminal_)
        return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total_ && now - last_draw_ < std::chrono::milliseconds(100))
        return;
    last_draw_ = now;
    drawn_ = true;
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    const double share = std::clamp(double(done) / total_, 0.0, 1.0);
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(share * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    char line[160];
    int n = std::snprintf(line, sizeof line, "\r%s [%s] %3d%%  %d/%d", label_.c_str(), bar.c_str(),
                          static_cast<int>(share * 100.0), done, total_);
    if (seconds_per_item_ > 0.0 && elapsed > 0.0 && done > 0 && n > 0)
        n += std::snprintf(line + n, sizeof line - n, "  %.1fx real time",
                           done * seconds_per_item_ / elapsed);
    if (done > 0 && done < total_ && n > 0) {
        const int remaining = static_cast<int>(std::lround(elapsed / done * (total_ - done)));
        std::snprintf(line + n, sizeof line - n, "  ETA %d:%02d ", remaining / 60, remaining % 60);
    }
    out_ << line << "\x1b[K" << std::flush;
}

void ProgressBar::clear() {
    if (terminal_ && drawn_)
        out_ << "\r\x1b[K" << std::flush;
    drawn_ = false;
}

}  // namespace mien::cli

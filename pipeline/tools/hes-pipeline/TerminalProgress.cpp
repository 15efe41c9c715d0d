#include "TerminalProgress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace hes::pipeline {

TerminalProgress::TerminalProgress(bool quiet) : quiet_(quiet), terminal_(isatty(2) == 1) {}

void TerminalProgress::stageStarted(std::size_t index, std::size_t count, const std::string& name) {
  index_ = index;
  count_ = count;
  name_ = name;
  if (!quiet_ && terminal_) draw(0.0);
}

void TerminalProgress::progress(double fraction) {
  if (!quiet_ && terminal_) draw(std::clamp(fraction, 0.0, 1.0));
}

void TerminalProgress::draw(double fraction) const {
  constexpr int kWidth = 30;
  // The whole chain's share done: finished stages plus the running one's fraction.
  const double done = (double(index_) + fraction) / double(std::max<std::size_t>(count_, 1));
  const int filled = int(done * kWidth + 0.5);
  std::fprintf(stderr, "\r[%-*s] %3d%% %zu/%zu %-12s", kWidth,
               std::string(std::size_t(filled), '#').c_str(), int(done * 100 + 0.5), index_ + 1,
               count_, name_.c_str());
  std::fflush(stderr);
}

void TerminalProgress::stageFinished(std::size_t index, const std::string& name, double ms,
                                     bool ok) {
  if (quiet_) return;
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "hes-pipeline: %zu/%zu %s %s in %.1f ms\n", index + 1, count_, name.c_str(),
               ok ? "done" : "failed", ms);
}

}  // namespace hes::pipeline

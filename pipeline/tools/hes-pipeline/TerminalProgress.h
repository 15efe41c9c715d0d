#pragma once

#include <cstddef>
#include <string>

#include "pipeline/stage/Runner.h"

namespace hes::pipeline {

// The runner's progress on stderr: a redrawn bar on a terminal, one line per finished stage when
// stderr is a file or a pipe (logs stay readable), nothing at all when quiet.
class TerminalProgress : public RunObserver {
 public:
  explicit TerminalProgress(bool quiet);
  void stageStarted(std::size_t index, std::size_t count, const std::string& name) override;
  void progress(double fraction) override;
  void stageFinished(std::size_t index, const std::string& name, double ms, bool ok) override;

 private:
  void draw(double fraction) const;
  bool quiet_;
  bool terminal_;
  std::size_t index_ = 0, count_ = 0;
  std::string name_;
};

}  // namespace hes::pipeline

#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "liver/LiverJob.h"

namespace hes {

// Where a background run stands, for the progress bar.
struct JobProgress {
  std::size_t stage = 0;  // 1-based index of the running step
  std::size_t stages = 0;
  std::string name;
  double fraction = 0.0;  // of the running step
  // Of the whole run, counting every step as one share.
  double overall() const;
  std::string label() const;
};

// The liver pipeline in a thread of its own, so the window stays live: started from the UI
// thread, polled from it each frame, cancellable. The job reads its input with a registry of
// its own: nothing of the viewer's is shared with the thread but this object.
class LiverJobThread {
 public:
  LiverJobThread() = default;
  ~LiverJobThread();  // cancels a run still going and waits for it
  LiverJobThread(const LiverJobThread&) = delete;
  LiverJobThread& operator=(const LiverJobThread&) = delete;

  void start(liver::LiverJobInput input);
  bool running() const { return running_.load(); }
  void cancel() { cancel_.store(true); }
  bool cancelRequested() const { return cancel_.load(); }
  JobProgress progress() const;
  // The result, once, after the run has ended.
  std::optional<liver::LiverJobResult> takeResult();

 private:
  class Observer;
  void join();

  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;  // guards progress_ and result_ (the UI reads them once a frame)
  JobProgress progress_;
  std::optional<liver::LiverJobResult> result_;
};

}  // namespace hes

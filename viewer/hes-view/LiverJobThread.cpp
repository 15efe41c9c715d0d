#include "LiverJobThread.h"

#include <algorithm>
#include <cmath>

#include "sg/io/Registry.h"

namespace hes {

double JobProgress::overall() const {
  if (stages == 0) return 0.0;
  const double done = double(stage > 0 ? stage - 1 : 0) + std::clamp(fraction, 0.0, 1.0);
  return std::clamp(done / double(stages), 0.0, 1.0);
}

std::string JobProgress::label() const {
  if (stages == 0) return "Starting";
  return std::to_string(stage) + "/" + std::to_string(stages) + " " + name + " " +
         std::to_string(int(std::lround(100.0 * std::clamp(fraction, 0.0, 1.0)))) + "%";
}

class LiverJobThread::Observer : public liver::LiverJobObserver {
 public:
  explicit Observer(LiverJobThread& owner) : owner_(owner) {}
  void stageStarted(std::size_t index, std::size_t count, const std::string& name) override {
    std::lock_guard lock(owner_.mutex_);
    owner_.progress_ = {index + 1, count, name, 0.0};
  }
  void stageFinished(std::size_t, const std::string&, double, bool) override {
    std::lock_guard lock(owner_.mutex_);
    owner_.progress_.fraction = 1.0;
  }
  void progress(double fraction) override {
    std::lock_guard lock(owner_.mutex_);
    owner_.progress_.fraction = fraction;
  }
  bool cancelled() const override { return owner_.cancel_.load(); }

 private:
  LiverJobThread& owner_;
};

LiverJobThread::~LiverJobThread() {
  cancel();
  join();
}

void LiverJobThread::join() {
  if (thread_.joinable()) thread_.join();
}

void LiverJobThread::start(liver::LiverJobInput input) {
  join();
  {
    std::lock_guard lock(mutex_);
    progress_ = {};
    result_.reset();
  }
  cancel_.store(false);
  running_.store(true);
  thread_ = std::thread([this, job = std::move(input)]() {
    sg::Registry registry;
    Observer observer(*this);
    liver::LiverJobResult result = liver::runLiverJob(job, registry, observer);
    {
      std::lock_guard lock(mutex_);
      result_ = std::move(result);
    }
    running_.store(false);
  });
}

JobProgress LiverJobThread::progress() const {
  std::lock_guard lock(mutex_);
  return progress_;
}

std::optional<liver::LiverJobResult> LiverJobThread::takeResult() {
  if (running_.load()) return std::nullopt;
  join();
  std::lock_guard lock(mutex_);
  return std::exchange(result_, std::nullopt);
}

}  // namespace hes

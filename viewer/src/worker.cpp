#include "worker.h"

namespace viewer {

Worker::Worker() : thread_([this] { loop(); }) {}

Worker::~Worker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  thread_.join();
}

void Worker::submit(const std::string& label, Job job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back({label, std::move(job), generation_});
    ++outstanding_;
  }
  cv_.notify_all();
}

void Worker::poll() {
  std::vector<std::pair<unsigned, Completion>> done;
  unsigned generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done.swap(done_);
    generation = generation_;
  }
  for (auto& [g, completion] : done) {
    if (g == generation && completion) completion();
    std::lock_guard<std::mutex> lock(mutex_);
    --outstanding_;
  }
}

void Worker::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++generation_;
  outstanding_ -= static_cast<int>(queue_.size());
  queue_.clear();
}

bool Worker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outstanding_ > 0;
}

std::string Worker::label() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

double Worker::secondsRunning() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_.empty()) return 0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void Worker::loop() {
  for (;;) {
    Entry entry;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      entry = std::move(queue_.front());
      queue_.pop_front();
      running_ = entry.label;
      started_ = std::chrono::steady_clock::now();
    }
    Completion completion = entry.job();
    std::lock_guard<std::mutex> lock(mutex_);
    running_.clear();
    done_.emplace_back(entry.generation, std::move(completion));
  }
}

}  // namespace viewer

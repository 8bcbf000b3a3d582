// One background thread for the viewer's long jobs (rendering a .scad file, TetGen, weight
// solves), so the window keeps drawing and orbiting meanwhile. A job runs on the worker and
// returns a completion that the main thread runs at its next poll(). cancel() drops the
// completions of every job already submitted (a job that is running finishes in the background,
// since TetGen and the solvers cannot be interrupted, but its result is discarded).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace viewer {

class Worker {
 public:
  using Completion = std::function<void()>;
  using Job = std::function<Completion()>;

  Worker();
  ~Worker();
  void submit(const std::string& label, Job job);
  /// Runs finished jobs' completions (main thread only).
  void poll();
  void cancel();
  /// True while a job is queued, running, or its completion has not been polled.
  bool busy() const;
  std::string label() const;
  double secondsRunning() const;

 private:
  struct Entry {
    std::string label;
    Job job;
    unsigned generation;
  };
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Entry> queue_;
  std::vector<std::pair<unsigned, Completion>> done_;
  std::string running_;
  std::chrono::steady_clock::time_point started_;
  int outstanding_ = 0;
  unsigned generation_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace viewer

#pragma once
// A progress bar with rate and ETA for long loops. It draws on stderr only when stderr is a
// terminal (and CI is unset), and is silent otherwise. Thread-safe: Advance() may be called
// from worker threads.
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace ft {

class Progress {
 public:
  // `label` prefixes the bar; `total` is the number of units of work.
  Progress(std::string label, std::int64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Marks `n` more units done and redraws (at most ~10 times per second).
  void Advance(std::int64_t n = 1);
  // Sets a short status text shown after the bar (e.g. the current loss).
  void SetStatus(const std::string& status);
  // Draws the final state and a newline.
  void Finish();

  // Whether bars are drawn in this process (stderr is a tty and $CI is unset).
  static bool Enabled();

 private:
  void Draw(bool force);

  std::string label_;
  std::string status_;
  std::int64_t total_;
  std::int64_t done_ = 0;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mu_;
};

// "1h02m", "3m05s", "12s".
std::string FormatDuration(double seconds);

}  // namespace ft

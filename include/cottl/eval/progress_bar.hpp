#pragma once
// Progress on stderr: a redrawn bar with rate and ETA on a terminal, plain periodic lines
// otherwise (logs, CI).

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

#include "cottl/eval/runner.hpp"

namespace cottl::eval {

class progress_bar {
 public:
  /// `terminal`: redraw in place (use isatty(fileno(out))). Plain lines come every
  /// `plain_every`.
  progress_bar(std::FILE* out, bool terminal,
               std::chrono::steady_clock::duration plain_every = std::chrono::seconds(5));
  /// Thread-safe; throttled to about 10 redraws a second.
  void update(const progress& p);
  /// Draws the last state and ends the line.
  void finish();

 private:
  void draw(const progress& p);
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::duration plain_every_;
  std::chrono::steady_clock::time_point last_{};
  progress last_progress_{};
  bool drawn_ = false;
  std::mutex mutex_;
};

/// "12.3/s", "ETA 1m05s" pieces, exposed for tests.
[[nodiscard]] std::string format_duration(std::chrono::steady_clock::duration d);

}  // namespace cottl::eval

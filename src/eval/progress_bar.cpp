#include "cottl/eval/progress_bar.hpp"

#include <string>

namespace cottl::eval {

std::string format_duration(std::chrono::steady_clock::duration d) {
  long long s = std::chrono::duration_cast<std::chrono::seconds>(d).count();
  if (s < 0) s = 0;
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", s);
  }
  return buf;
}

progress_bar::progress_bar(std::FILE* out, bool terminal,
                           std::chrono::steady_clock::duration plain_every)
    : out_(out), terminal_(terminal), plain_every_(plain_every) {}

void progress_bar::update(const progress& p) {
  std::lock_guard lock(mutex_);
  last_progress_ = p;
  const auto now = std::chrono::steady_clock::now();
  const auto every = terminal_ ? std::chrono::steady_clock::duration(std::chrono::milliseconds(100))
                               : plain_every_;
  if (drawn_ && now - last_ < every && p.done != p.todo) return;
  last_ = now;
  draw(p);
}

void progress_bar::draw(const progress& p) {
  const double secs = std::chrono::duration<double>(p.elapsed).count();
  const double rate = secs > 0 ? static_cast<double>(p.done) / secs : 0.0;
  const std::size_t left = p.todo > p.done ? p.todo - p.done : 0;
  const std::string eta =
      rate > 0 ? format_duration(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(static_cast<double>(left) / rate)))
               : "?";
  const double frac = p.todo ? static_cast<double>(p.done) / static_cast<double>(p.todo) : 1.0;
  if (terminal_) {
    constexpr int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    std::fprintf(out_, "\r[%s] %zu/%zu %5.1f%%  %.1f/s  ETA %s   ", bar.c_str(), p.done, p.todo,
                 100.0 * frac, rate, eta.c_str());
  } else {
    std::fprintf(out_, "progress: %zu/%zu (%.1f%%), %.1f/s, ETA %s%s\n", p.done, p.todo,
                 100.0 * frac, rate, eta.c_str(),
                 p.resumed ? (", " + std::to_string(p.resumed) + " resumed").c_str() : "");
  }
  std::fflush(out_);
  drawn_ = true;
}

void progress_bar::finish() {
  std::lock_guard lock(mutex_);
  if (!drawn_) return;
  if (terminal_) {
    draw(last_progress_);
    std::fputc('\n', out_);
  }
  std::fflush(out_);
}

}  // namespace cottl::eval

#include "cottl/eval/progress_bar.hpp"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace cottl::eval {
namespace {

using namespace std::chrono_literals;

std::string drain(std::FILE* f) {
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  return out;
}

TEST(progress_bar, durations) {
  EXPECT_EQ(format_duration(7s), "7s");
  EXPECT_EQ(format_duration(65s), "1m05s");
  EXPECT_EQ(format_duration(3h + 4min), "3h04m");
  EXPECT_EQ(format_duration(-3s), "0s");
}

TEST(progress_bar, plain_lines_carry_counts_rate_and_eta) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  progress_bar bar(f, false, 1h);
  bar.update({.done = 10, .todo = 40, .resumed = 5, .elapsed = 2s});
  bar.update({.done = 11, .todo = 40, .elapsed = 3s});  // throttled
  bar.update({.done = 40, .todo = 40, .elapsed = 8s});  // the last one always shows
  bar.finish();
  const std::string out = drain(f);
  EXPECT_NE(out.find("progress: 10/40 (25.0%), 5.0/s, ETA 6s, 5 resumed\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("11/40"), std::string::npos);
  EXPECT_NE(out.find("40/40 (100.0%)"), std::string::npos);
  std::fclose(f);
}

TEST(progress_bar, terminal_mode_redraws_one_line) {
  std::FILE* f = std::tmpfile();
  progress_bar bar(f, true);
  bar.update({.done = 15, .todo = 30, .elapsed = 3s});
  bar.finish();
  const std::string out = drain(f);
  EXPECT_EQ(out.front(), '\r');
  EXPECT_NE(out.find("[###############...............] 15/30"), std::string::npos) << out;
  EXPECT_NE(out.find("ETA 3s"), std::string::npos);
  EXPECT_EQ(out.back(), '\n');
  std::fclose(f);
}

}  // namespace
}  // namespace cottl::eval

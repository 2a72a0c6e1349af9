#include "cottl/eval/scripted.hpp"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

namespace cottl::eval {
namespace {

TEST(scripted, answers_fails_and_counts) {
  const scripted_translator t({{"go red", "F red"}, {"boom", "!server down"}, {"junk", "F ("}},
                              {});
  const auto ok = t.translate("  go red ");
  ASSERT_TRUE(ok.value.valid());
  EXPECT_EQ(ok.text, "F red");
  EXPECT_FALSE(ok.failure);
  const auto down = t.translate("boom");
  EXPECT_FALSE(down.value.valid());
  ASSERT_TRUE(down.failure);
  EXPECT_EQ(down.failure->message, "server down");
  EXPECT_EQ(t.translate("junk").failure->code, errc::model);
  EXPECT_EQ(t.translate("unknown").failure->code, errc::not_found);
  EXPECT_EQ(t.calls(), 4u);
}

TEST(scripted, from_file_names_the_bad_line) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("cottl_eval_script_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(path) << "go; then red;F red\n\nno separator here\n";
  const auto t = scripted_translator::from_file(path, {});
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().where, path.string() + ":3");
  std::ofstream(path) << "go; then red;F red\n";
  const auto good = scripted_translator::from_file(path, {});
  ASSERT_TRUE(good);
  EXPECT_TRUE(good->translate("go; then red").value.valid());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cottl::eval

#include "cottl/eval/dataset.hpp"

#include <gtest/gtest.h>

#include "eval_fixture.hpp"

namespace cottl::eval {
namespace {

TEST(dataset, marks_malformed_and_unparseable_lines_and_keeps_line_numbers) {
  const auto d = testing::rooms_domain();
  const auto data = parse_dataset(testing::small_dataset, "small", d.parse_options());
  ASSERT_TRUE(data) << data.error().what();
  EXPECT_EQ(data->items.size(), 13u);  // 14 lines, one blank
  EXPECT_EQ(data->count(line_status::usable), 11u);
  EXPECT_EQ(data->count(line_status::malformed), 1u);
  EXPECT_EQ(data->count(line_status::gold_unparseable), 1u);
  const dataset_item& bad = data->items[7];
  EXPECT_EQ(bad.line, 8u);
  EXPECT_EQ(bad.status, line_status::malformed);
  EXPECT_NE(bad.problem.find("no ';'"), std::string::npos);
  const dataset_item& unparsed = data->items[8];
  EXPECT_EQ(unparsed.line, 9u);
  EXPECT_EQ(unparsed.status, line_status::gold_unparseable);
  EXPECT_FALSE(unparsed.gold.valid());
  EXPECT_NE(unparsed.problem.find("column"), std::string::npos);
  EXPECT_EQ(data->items[9].line, 11u);  // the blank line 10 is skipped, numbering kept
}

TEST(dataset, splits_at_the_last_semicolon) {
  const auto d = testing::rooms_domain();
  const auto data = parse_dataset("go to red; then blue;F (red & F blue)\r\n", "x", d.parse_options());
  ASSERT_TRUE(data);
  ASSERT_EQ(data->items.size(), 1u);
  EXPECT_EQ(data->items[0].instruction, "go to red; then blue");
  EXPECT_EQ(data->items[0].status, line_status::usable);
  EXPECT_EQ(data->items[0].gold_text, "F (red & F blue)");
}

TEST(dataset, empty_parts_are_malformed) {
  const auto d = testing::rooms_domain();
  const auto data = parse_dataset(";F red\ngo;\n", "x", d.parse_options());
  ASSERT_TRUE(data);
  ASSERT_EQ(data->items.size(), 2u);
  EXPECT_EQ(data->items[0].status, line_status::malformed);
  EXPECT_EQ(data->items[0].problem, "empty instruction");
  EXPECT_EQ(data->items[1].problem, "empty gold formula");
}

TEST(dataset, limit_and_hash) {
  const auto d = testing::rooms_domain();
  const auto a = parse_dataset(testing::small_dataset, "x", d.parse_options(), 3);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->items.size(), 3u);
  const auto b = parse_dataset(testing::small_dataset, "x", d.parse_options());
  EXPECT_EQ(a->hash, b->hash);  // the hash is of the whole file, whatever the limit
  const auto c = parse_dataset("go to the red room;F red\n", "x", d.parse_options());
  EXPECT_NE(b->hash, c->hash);
  EXPECT_EQ(hash_hex(0x1234), "0000000000001234");
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
}

TEST(dataset, invalid_utf8_is_an_error_naming_the_line) {
  const auto d = testing::rooms_domain();
  const auto r = parse_dataset("go;F red\ngo \xff;F red\n", "bad.txt", d.parse_options());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "bad.txt:2");
}

TEST(dataset, missing_file_is_an_io_error) {
  const auto r = load_dataset("/nonexistent/x.txt", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, errc::io);
}

}  // namespace
}  // namespace cottl::eval

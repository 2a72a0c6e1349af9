#include "cottl/eval/store.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace cottl::eval {
namespace {

std::filesystem::path temp_db(const char* name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("cottl_eval_store_" + std::to_string(::getpid()) + "_" + name + ".db");
  std::filesystem::remove(p);
  std::filesystem::remove(p.string() + "-wal");
  std::filesystem::remove(p.string() + "-shm");
  return p;
}

result_row make_row(int run, std::size_t line, const char* verdict) {
  result_row r;
  r.run = run;
  r.line = line;
  r.instruction = "go to the red room";
  r.gold = "F red";
  r.structure = "F p1";
  r.prediction = "F red";
  r.verdict = verdict;
  r.prompt_tokens = 12;
  r.latency_ms = 3.5;
  return r;
}

TEST(store, rows_round_trip_and_the_primary_key_forbids_duplicates) {
  auto db = store::open(":memory:");
  ASSERT_TRUE(db) << db.error().what();
  auto first = db->put(make_row(1, 4, verdict_correct));
  ASSERT_TRUE(first);
  EXPECT_TRUE(*first);
  auto again = db->put(make_row(1, 4, verdict_wrong));
  ASSERT_TRUE(again);
  EXPECT_FALSE(*again);  // kept the first
  ASSERT_TRUE(db->put(make_row(2, 4, verdict_wrong)));
  ASSERT_TRUE(db->put(make_row(1, 2, verdict_no_answer)));
  const auto rows = db->rows();
  ASSERT_TRUE(rows);
  ASSERT_EQ(rows->size(), 3u);
  EXPECT_EQ((*rows)[0].line, 2u);  // ordered by run, then line
  EXPECT_EQ((*rows)[1].verdict, verdict_correct);
  EXPECT_EQ((*rows)[1].prompt_tokens, 12u);
  EXPECT_DOUBLE_EQ((*rows)[1].latency_ms, 3.5);
  EXPECT_EQ(db->rows(2)->size(), 1u);
  EXPECT_EQ(*db->row_count(), 3u);
  const auto done = db->done();
  EXPECT_TRUE(done->contains({2, 4}));
  EXPECT_FALSE(done->contains({2, 2}));
}

TEST(store, configuration_is_recorded_once_and_a_different_one_is_refused) {
  const auto path = temp_db("config");
  {
    auto db = store::open(path);
    ASSERT_TRUE(db);
    ASSERT_TRUE(db->bind_config({{"dataset_hash", "abc"}, {"domain", "rooms"}}));
    ASSERT_TRUE(db->put(make_row(1, 1, verdict_correct)));
  }
  auto db = store::open(path);
  ASSERT_TRUE(db);
  EXPECT_TRUE(db->bind_config({{"dataset_hash", "abc"}, {"domain", "rooms"}}));
  const auto refused = db->bind_config({{"dataset_hash", "def"}, {"domain", "rooms"}});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, errc::invalid_input);
  EXPECT_NE(refused.error().message.find("dataset_hash = 'abc'"), std::string::npos);
  EXPECT_NE(refused.error().message.find("refusing to resume"), std::string::npos);
  EXPECT_EQ(*db->row_count(), 1u);  // the row survived the reopen
  std::filesystem::remove(path);
}

TEST(store, a_row_and_its_cache_entry_are_written_together) {
  auto db = store::open(":memory:");
  ASSERT_TRUE(db);
  const cache_entry e{"rules|go to the <p1>", 1, "F p1", "why", 1};
  ASSERT_TRUE(db->put(make_row(1, 1, verdict_correct), e));
  const auto entries = db->cache_entries();
  ASSERT_TRUE(entries);
  ASSERT_EQ(entries->size(), 1u);
  EXPECT_EQ((*entries)[0].shape, "F p1");
  EXPECT_EQ((*entries)[0].source_line, 1u);
  EXPECT_EQ(*db->row_count(), 1u);
}

TEST(store, meta_values) {
  auto db = store::open(":memory:");
  ASSERT_TRUE(db);
  EXPECT_FALSE(db->meta("summary")->has_value());
  ASSERT_TRUE(db->set_meta("summary", "{}"));
  ASSERT_TRUE(db->set_meta("summary", "{\"a\":1}"));
  EXPECT_EQ(db->meta("summary")->value(), "{\"a\":1}");
}

TEST(store, a_file_that_is_not_a_database_is_a_clear_error) {
  const auto path = temp_db("garbage");
  std::ofstream(path) << "this is not sqlite, just some text that is long enough to matter\n";
  const auto db = store::open(path);
  ASSERT_FALSE(db);
  EXPECT_EQ(db.error().code, errc::io);
  EXPECT_EQ(db.error().where, path.string());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cottl::eval

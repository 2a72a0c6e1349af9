#include "cottl/eval/runner.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "cottl/automata/check.hpp"
#include "cottl/eval/lifted_cache.hpp"
#include "cottl/eval/rate_limit.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/rewrite.hpp"

namespace cottl::eval {

checker automata_checker(std::size_t max_states, std::chrono::milliseconds time) {
  automata::limits bounds;
  bounds.max_states = max_states;
  bounds.time = time;
  checker c;
  c.equivalent = [bounds](ltl::formula f, ltl::formula g) -> result<bool> {
    COTTL_ASSIGN_OR_RETURN(const automata::equivalence e, automata::equivalent(f, g, bounds));
    return e.equivalent;
  };
  c.implies = [bounds](ltl::formula f, ltl::formula g) -> result<bool> {
    return automata::implies(f, g, bounds);
  };
  return c;
}

void score(result_row& row, const nlp::translation& answer, ltl::formula gold,
           const checker& check, ltl::notation style,
           const std::vector<std::string>& propositions) {
  if (!answer.value) {
    row.verdict = verdict_no_answer;
    row.failure = answer.failure ? answer.failure->what() : "the backend gave no formula";
    return;
  }
  // Printed from the formula (not the backend's text), so that equal answers read the same
  // whether they came from the backend or from the lifted cache.
  row.prediction = propositions.empty() ? ltl::print(answer.value, style)
                                        : ltl::print(answer.value, style, propositions);
  if (answer.value == gold) {
    row.verdict = verdict_correct;
    return;
  }
  const result<bool> same = check.equivalent(answer.value, gold);
  if (!same) {
    row.verdict = verdict_undecided;
    row.failure = same.error().what();
    return;
  }
  if (*same) {
    row.verdict = verdict_correct;
    return;
  }
  row.verdict = verdict_wrong;
  row.error_kind = to_string(classify(answer.value, gold, check.implies));
}

namespace {

struct job {
  int run;
  const dataset_item* item;
};

// What the writer commits: a row, and, for the instruction whose answer seeded the cache,
// the cache entry in the same transaction.
struct write_item {
  result_row row;
  std::optional<cache_entry> entry;
};

class writer {
 public:
  writer(store& db, const run_options& options, std::size_t todo, std::size_t resumed)
      : db_(db), options_(options), todo_(todo), resumed_(resumed),
        start_(std::chrono::steady_clock::now()), thread_([this] { loop(); }) {}

  void push(write_item item) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(item));
    }
    cv_.notify_one();
  }

  /// Waits for the queue to drain; returns the first database error.
  result<std::size_t> close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    cv_.notify_one();
    thread_.join();
    if (error_) return tl::unexpected(*error_);
    return written_;
  }

  [[nodiscard]] bool failed() const { return failed_.load(); }

 private:
  void loop() {
    for (;;) {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [this] { return closed_ || !queue_.empty(); });
      if (queue_.empty()) return;
      write_item item = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      if (failed_) continue;
      result<void> r = commit(item);
      if (!r) {
        error_ = r.error();
        failed_ = true;
        continue;
      }
      ++written_;
      if (options_.on_progress) {
        options_.on_progress(progress{written_, todo_, resumed_,
                                      std::chrono::steady_clock::now() - start_});
      }
    }
  }

  result<void> commit(const write_item& item) {
    // With an entry, both in one transaction: a killed run never holds a cache entry
    // without the row it came from.
    auto r = item.entry ? db_.put(item.row, *item.entry) : db_.put(item.row);
    if (!r) return tl::unexpected(r.error());
    return {};
  }

  store& db_;
  const run_options& options_;
  std::size_t todo_, resumed_, written_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<write_item> queue_;
  bool closed_ = false;
  std::atomic<bool> failed_{false};
  std::optional<error> error_;
  std::thread thread_;
};

}  // namespace

result<run_stats> run_evaluation(const dataset& data, const nlp::translator& t,
                                 const nlp::grounder* g, store& db, const checker& check,
                                 const run_options& options) {
  run_stats stats;
  COTTL_ASSIGN_OR_RETURN(const auto done, db.done());
  const bool caching = options.use_cache && g != nullptr;
  lifted_cache cache;
  if (caching) {
    COTTL_ASSIGN_OR_RETURN(const auto entries, db.cache_entries());
    for (const cache_entry& e : entries) {
      const ltl::parse_result shape = ltl::parse(e.shape);
      if (!shape) continue;  // an unreadable entry is recomputed, never trusted
      cache.preload(e.key, e.run, cache_hit{shape.value, e.reasoning, e.source_line});
    }
  }
  std::vector<job> jobs;
  for (int run = 1; run <= options.runs; ++run) {
    for (const dataset_item& item : data.items) {
      if (item.status != line_status::usable) continue;
      if (done.contains({run, item.line})) {
        ++stats.resumed;
      } else {
        jobs.push_back({run, &item});
      }
    }
  }
  stats.todo = jobs.size();
  if (jobs.empty()) return stats;

  rate_limiter limiter(options.rate);
  writer out(db, options, jobs.size(), stats.resumed);
  std::atomic<std::size_t> next{0}, calls{0}, hits{0};
  std::atomic<bool> stopped{false};

  auto work = [&] {
    for (;;) {
      if ((options.stop && options.stop->load()) || out.failed()) {
        stopped = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      const job& j = jobs[i];
      write_item w;
      result_row& row = w.row;
      row.run = j.run;
      row.line = j.item->line;
      row.instruction = j.item->instruction;
      row.gold = j.item->gold_text;
      row.structure = ltl::to_string(ltl::lift(j.item->gold).shape);

      lifted_instruction li;
      std::string key;
      bool claimed = false;
      std::optional<nlp::translation> answer;
      if (caching) {
        li = lift_instruction(j.item->instruction, *g);
        row.lifted = li.text;
        key = options.backend_key + "\x1f" + li.text;
        if (auto hit = cache.lookup_or_claim(key, j.run)) {
          nlp::translation a;
          a.value = unlift_prediction(hit->shape, li);
          a.reasoning = "(lifted cache: the answer for line " + std::to_string(hit->source_line) +
                        ", propositions substituted) " + hit->reasoning;
          answer = std::move(a);
          row.cached = true;
          ++hits;
        } else {
          claimed = true;
        }
      }
      if (!answer) {
        limiter.acquire();
        const auto t0 = std::chrono::steady_clock::now();
        try {
          answer = t.translate(j.item->instruction);
        } catch (const std::exception& e) {
          nlp::translation a;
          a.failure = error{errc::internal, std::string("backend threw: ") + e.what(), {}};
          answer = std::move(a);
        }
        ++calls;
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        row.latency_ms = answer->latency_ms > 0 ? answer->latency_ms : ms;
        row.requests = answer->tokens.requests;
        row.prompt_tokens = answer->tokens.prompt_tokens;
        row.completion_tokens = answer->tokens.completion_tokens;
      }
      row.reasoning = answer->reasoning;
      score(row, *answer, j.item->gold, check, options.style, options.propositions);

      std::optional<cache_hit> seed;
      if (claimed && answer->value) {
        if (auto shape = lift_prediction(answer->value, li)) {
          seed = cache_hit{*shape, answer->reasoning, j.item->line};
          w.entry = cache_entry{key, j.run, ltl::to_string(*shape), answer->reasoning,
                                j.item->line};
        }
      }
      out.push(std::move(w));
      if (claimed) {
        if (seed) {
          cache.fulfil(key, j.run, std::move(*seed));
        } else {
          cache.abandon(key, j.run);
        }
      }
    }
  };

  const int n = std::max(1, options.jobs);
  std::vector<std::thread> pool;
  for (int k = 0; k < n; ++k) pool.emplace_back(work);
  for (auto& th : pool) th.join();
  COTTL_ASSIGN_OR_RETURN(stats.written, out.close());
  stats.translator_calls = calls;
  stats.cache_hits = hits;
  stats.interrupted = stopped && stats.written < stats.todo;
  return stats;
}

}  // namespace cottl::eval

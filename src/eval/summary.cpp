#include "cottl/eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace cottl::eval {

namespace {

double sample_stddev(const std::vector<double>& xs, double mean) {
  if (xs.size() < 2) return 0.0;
  double sq = 0.0;
  for (const double x : xs) sq += (x - mean) * (x - mean);
  const double sd = std::sqrt(sq / static_cast<double>(xs.size() - 1));
  return sd < 1e-12 ? 0.0 : sd;  // identical runs: no rounding noise in the table
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace

summary summarize_rows(const std::vector<result_row>& rows, int runs, std::size_t expected,
                       std::size_t examples_per_kind) {
  summary s;
  s.usable = expected;
  for (int r = 1; r <= runs; ++r) s.runs.push_back(run_figures{.run = r, .expected = expected});
  std::map<std::string, structure_figures> structures;
  std::map<std::string, error_kind_figures> kinds;
  std::set<std::string> lifted;
  for (const result_row& row : rows) {
    if (row.run < 1 || row.run > runs) continue;
    run_figures& f = s.runs[static_cast<std::size_t>(row.run - 1)];
    ++f.total;
    if (row.cached) ++f.cached;
    auto& st = structures[row.structure];
    st.shape = row.structure;
    ++st.total;
    if (row.run == 1 && !row.lifted.empty()) lifted.insert(row.lifted);
    if (row.verdict == verdict_correct) {
      ++f.correct;
      ++st.correct;
    } else if (row.verdict == verdict_wrong) {
      ++f.wrong;
      auto& k = kinds[row.error_kind];
      k.kind = row.error_kind;
      ++k.count;
      if (k.examples.size() < examples_per_kind) {
        k.examples.push_back({row.run, row.line, row.instruction, row.gold, row.prediction});
      }
    } else if (row.verdict == verdict_no_answer) {
      ++f.no_answer;
    } else {
      ++f.undecided;
    }
  }
  std::vector<double> accuracies;
  s.complete = true;
  for (run_figures& f : s.runs) {
    f.accuracy = f.total ? static_cast<double>(f.correct) / static_cast<double>(f.total) : 0.0;
    accuracies.push_back(f.accuracy);
    s.correct += f.correct;
    s.wrong += f.wrong;
    s.no_answer += f.no_answer;
    s.undecided += f.undecided;
    s.total += f.total;
    s.cache_saved += f.cached;
    if (f.total != f.expected) s.complete = false;
  }
  s.accuracy = s.total ? static_cast<double>(s.correct) / static_cast<double>(s.total) : 0.0;
  double sum = 0.0;
  for (const double a : accuracies) sum += a;
  s.mean = accuracies.empty() ? 0.0 : sum / static_cast<double>(accuracies.size());
  s.stddev = sample_stddev(accuracies, s.mean);
  s.distinct_lifted = lifted.size();
  for (auto& [_, st] : structures) s.structures.push_back(st);
  std::stable_sort(s.structures.begin(), s.structures.end(),
                   [](const auto& a, const auto& b) { return a.total > b.total; });
  for (auto& [_, k] : kinds) s.errors.push_back(k);
  std::stable_sort(s.errors.begin(), s.errors.end(),
                   [](const auto& a, const auto& b) { return a.count > b.count; });
  return s;
}

result<summary> summarize(const dataset& data, const store& db, int runs,
                          std::size_t examples_per_kind) {
  COTTL_ASSIGN_OR_RETURN(const auto all, db.rows());
  std::set<std::size_t> usable_lines;
  for (const dataset_item& it : data.items) {
    if (it.status == line_status::usable) usable_lines.insert(it.line);
  }
  std::vector<result_row> rows;
  for (const result_row& r : all) {
    if (usable_lines.contains(r.line)) rows.push_back(r);
  }
  summary s = summarize_rows(rows, runs, usable_lines.size(), examples_per_kind);
  COTTL_ASSIGN_OR_RETURN(s.config, db.config());
  s.dataset = data.name;
  s.lines = data.items.size();
  s.gold_unparseable = data.count(line_status::gold_unparseable);
  s.malformed = data.count(line_status::malformed);
  for (const dataset_item& it : data.items) {
    if (it.status == line_status::usable) continue;
    s.problems.push_back({it.line, to_string(it.status), it.problem,
                          it.status == line_status::malformed && it.gold_text.empty()
                              ? it.instruction
                              : it.gold_text});
  }
  return s;
}

nlohmann::json to_json(const summary& s) {
  using nlohmann::json;
  json runs = json::array();
  for (const run_figures& f : s.runs) {
    runs.push_back({{"run", f.run},
                    {"accuracy", f.accuracy},
                    {"correct", f.correct},
                    {"wrong", f.wrong},
                    {"no_answer", f.no_answer},
                    {"undecided", f.undecided},
                    {"total", f.total},
                    {"expected", f.expected},
                    {"gold_unparseable", s.gold_unparseable},
                    {"cached", f.cached}});
  }
  json structures = json::array();
  for (const auto& st : s.structures) {
    structures.push_back({{"structure", st.shape},
                          {"correct", st.correct},
                          {"total", st.total},
                          {"accuracy", st.total ? double(st.correct) / double(st.total) : 0.0}});
  }
  json errors = json::array();
  for (const auto& k : s.errors) {
    json ex = json::array();
    for (const auto& e : k.examples) {
      ex.push_back({{"run", e.run},
                    {"line", e.line},
                    {"instruction", e.instruction},
                    {"gold", e.gold},
                    {"prediction", e.prediction}});
    }
    errors.push_back({{"kind", k.kind}, {"count", k.count}, {"examples", ex}});
  }
  json problems = json::array();
  for (const auto& p : s.problems) {
    problems.push_back(
        {{"line", p.line}, {"status", p.status}, {"problem", p.problem}, {"text", p.text}});
  }
  json config = json::object();
  for (const auto& [k, v] : s.config) config[k] = v;
  return json{{"dataset", s.dataset},
              {"accuracy", s.accuracy},
              {"mean", s.mean},
              {"stddev", s.stddev},
              {"correct", s.correct},
              {"wrong", s.wrong},
              {"no_answer", s.no_answer},
              {"undecided", s.undecided},
              {"total", s.total},
              {"lines", s.lines},
              {"usable", s.usable},
              {"gold_unparseable", s.gold_unparseable},
              {"malformed", s.malformed},
              {"complete", s.complete},
              {"cache_saved", s.cache_saved},
              {"distinct_lifted", s.distinct_lifted},
              {"runs", runs},
              {"structures", structures},
              {"errors", errors},
              {"problems", problems},
              {"config", config}};
}

summary summary_from_json(const nlohmann::json& j) {
  summary s;
  s.dataset = j.value("dataset", "");
  s.accuracy = j.value("accuracy", 0.0);
  s.mean = j.value("mean", 0.0);
  s.stddev = j.value("stddev", 0.0);
  s.correct = j.value("correct", std::size_t{0});
  s.wrong = j.value("wrong", std::size_t{0});
  s.no_answer = j.value("no_answer", std::size_t{0});
  s.undecided = j.value("undecided", std::size_t{0});
  s.total = j.value("total", std::size_t{0});
  s.lines = j.value("lines", std::size_t{0});
  s.usable = j.value("usable", std::size_t{0});
  s.gold_unparseable = j.value("gold_unparseable", std::size_t{0});
  s.malformed = j.value("malformed", std::size_t{0});
  s.complete = j.value("complete", false);
  s.cache_saved = j.value("cache_saved", std::size_t{0});
  s.distinct_lifted = j.value("distinct_lifted", std::size_t{0});
  if (j.contains("runs")) {
    for (const auto& r : j["runs"]) {
      run_figures f;
      f.run = r.value("run", 1);
      f.accuracy = r.value("accuracy", 0.0);
      f.correct = r.value("correct", std::size_t{0});
      f.wrong = r.value("wrong", std::size_t{0});
      f.no_answer = r.value("no_answer", std::size_t{0});
      f.undecided = r.value("undecided", std::size_t{0});
      f.total = r.value("total", std::size_t{0});
      f.expected = r.value("expected", std::size_t{0});
      f.cached = r.value("cached", std::size_t{0});
      s.runs.push_back(f);
    }
  }
  if (j.contains("structures")) {
    for (const auto& st : j["structures"]) {
      s.structures.push_back({st.value("structure", ""), st.value("correct", std::size_t{0}),
                              st.value("total", std::size_t{0})});
    }
  }
  if (j.contains("errors")) {
    for (const auto& k : j["errors"]) {
      error_kind_figures f{k.value("kind", ""), k.value("count", std::size_t{0}), {}};
      for (const auto& e : k.value("examples", nlohmann::json::array())) {
        f.examples.push_back({e.value("run", 1), e.value("line", std::size_t{0}),
                              e.value("instruction", ""), e.value("gold", ""),
                              e.value("prediction", "")});
      }
      s.errors.push_back(std::move(f));
    }
  }
  if (j.contains("config")) {
    for (const auto& [k, v] : j["config"].items()) {
      if (v.is_string()) s.config[k] = v.get<std::string>();
    }
  }
  return s;
}

std::string to_text(const summary& s, std::size_t max_structures) {
  std::string out;
  auto pct = [](double x) { return fixed(100.0 * x, 1) + "%"; };
  out += "dataset " + s.dataset + ": " + std::to_string(s.lines) + " lines, " +
         std::to_string(s.usable) + " scored, " + std::to_string(s.gold_unparseable) +
         " gold unparseable, " + std::to_string(s.malformed) + " malformed\n";
  for (const run_figures& f : s.runs) {
    out += "  run " + std::to_string(f.run) + ": " + pct(f.accuracy) + "  (" +
           std::to_string(f.correct) + " correct, " + std::to_string(f.wrong) + " wrong, " +
           std::to_string(f.no_answer) + " no answer, " + std::to_string(f.undecided) +
           " undecided, of " + std::to_string(f.total) +
           (f.total == f.expected ? "" : " — incomplete, " + std::to_string(f.expected) + " due") +
           "; " + std::to_string(f.cached) + " from cache)\n";
  }
  out += "  accuracy " + fixed(100.0 * s.mean, 1) + " ± " + fixed(100.0 * s.stddev, 1) +
         " % over " + std::to_string(s.runs.size()) + " run(s); " + std::to_string(s.correct) +
         "/" + std::to_string(s.total) + " correct\n";
  out += "  lifted cache: " + std::to_string(s.cache_saved) + " translator calls saved; " +
         std::to_string(s.distinct_lifted) + " distinct lifted instructions\n";
  if (!s.structures.empty()) out += "  accuracy per lifted gold structure:\n";
  for (std::size_t i = 0; i < s.structures.size() && i < max_structures; ++i) {
    const auto& st = s.structures[i];
    out += "    " + pct(st.total ? double(st.correct) / double(st.total) : 0.0) + "  " +
           std::to_string(st.correct) + "/" + std::to_string(st.total) + "  " + st.shape + "\n";
  }
  if (!s.errors.empty()) out += "  error kinds:\n";
  for (const auto& k : s.errors) {
    out += "    " + std::to_string(k.count) + "  " + k.kind + "\n";
    for (const auto& e : k.examples) {
      out += "        line " + std::to_string(e.line) + ": \"" + e.instruction + "\"  gold " +
             e.gold + "  got " + e.prediction + "\n";
    }
  }
  if (!s.problems.empty()) out += "  lines not scored:\n";
  for (const auto& p : s.problems) {
    out += "    line " + std::to_string(p.line) + ": " + p.status + ": " + p.problem + "  [" +
           p.text + "]\n";
  }
  return out;
}

}  // namespace cottl::eval

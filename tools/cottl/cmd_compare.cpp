// cottl compare: the instructions whose verdict differs between two evaluation runs
// (two result databases, or DB:RUN to pick a run; run 1 by default).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "cottl/eval/store.hpp"

namespace cottl::cli {

namespace {

struct run_ref {
  std::string db;
  int run = 1;
  std::string label;
};

// "a.db" or "a.db:2"; a file that exists under the full name wins over the DB:RUN reading.
result<run_ref> parse_ref(const std::string& text) {
  if (std::filesystem::exists(text)) return run_ref{text, 1, text};
  const std::size_t at = text.rfind(':');
  if (at != std::string::npos && at + 1 < text.size()) {
    const std::string tail = text.substr(at + 1);
    if (tail.find_first_not_of("0123456789") == std::string::npos && tail.size() < 6) {
      const std::string db = text.substr(0, at);
      const int run = std::stoi(tail);
      if (run < 1) return fail(errc::invalid_input, "runs are numbered from 1", text);
      if (!std::filesystem::exists(db)) return fail(errc::not_found, "no such database", db);
      return run_ref{db, run, text};
    }
  }
  return fail(errc::not_found, "no such database (expected DB or DB:RUN)", text);
}

int fail_with(const error& e) {
  std::fprintf(stderr, "cottl compare: error: %s\n", e.what().c_str());
  return exit_error;
}

int run_compare(int argc, char** argv) {
  CLI::App app{"List the instructions whose verdict (correct, wrong, no_answer, undecided) "
               "differs between two evaluation runs. Exit status 0 when none differs, 1 when "
               "some do, 2 on an error.",
               "cottl compare"};
  std::string a_text, b_text;
  bool json = false;
  app.add_option("RUN_A", a_text, "a results database, or DB:RUN (run 1 by default)")->required();
  app.add_option("RUN_B", b_text, "the other one")->required();
  app.add_flag("--json", json, "one JSON object per differing line, then a summary object");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  auto a = parse_ref(a_text);
  if (!a) return fail_with(a.error());
  auto b = parse_ref(b_text);
  if (!b) return fail_with(b.error());
  auto da = eval::store::open(a->db);
  if (!da) return fail_with(da.error());
  auto db = eval::store::open(b->db);
  if (!db) return fail_with(db.error());
  auto ca = da->config();
  if (!ca) return fail_with(ca.error());
  auto cb = db->config();
  if (!cb) return fail_with(cb.error());
  if ((*ca)["dataset_hash"] != (*cb)["dataset_hash"]) {
    std::fprintf(stderr, "cottl compare: warning: the two runs are on different datasets (%s, %s)"
                         "; comparing by line number\n",
                 (*ca)["dataset"].c_str(), (*cb)["dataset"].c_str());
  }
  auto ra = da->rows(a->run);
  if (!ra) return fail_with(ra.error());
  auto rb = db->rows(b->run);
  if (!rb) return fail_with(rb.error());
  if (ra->empty()) return fail_with(error{errc::not_found, "no rows for run " + std::to_string(a->run), a->db});
  if (rb->empty()) return fail_with(error{errc::not_found, "no rows for run " + std::to_string(b->run), b->db});
  std::map<std::size_t, const eval::result_row*> by_line;
  for (const auto& r : *rb) by_line[r.line] = &r;
  std::size_t differ = 0, only_a = 0, same = 0, a_better = 0, b_better = 0;
  for (const auto& r : *ra) {
    const auto it = by_line.find(r.line);
    if (it == by_line.end()) {
      ++only_a;
      continue;
    }
    const eval::result_row& o = *it->second;
    by_line.erase(it);
    if (r.verdict == o.verdict) {
      ++same;
      continue;
    }
    ++differ;
    if (r.verdict == eval::verdict_correct) ++a_better;
    if (o.verdict == eval::verdict_correct) ++b_better;
    if (json) {
      std::cout << nlohmann::json{{"line", r.line},
                                  {"instruction", r.instruction},
                                  {"gold", r.gold},
                                  {"a", {{"verdict", r.verdict}, {"prediction", r.prediction}}},
                                  {"b", {{"verdict", o.verdict}, {"prediction", o.prediction}}}}
                       .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                << '\n';
    } else {
      std::cout << "line " << r.line << ": " << r.verdict << " -> " << o.verdict << "  \""
                << r.instruction << "\"\n    gold " << r.gold << "\n    A: "
                << (r.prediction.empty() ? "(none)" : r.prediction) << "\n    B: "
                << (o.prediction.empty() ? "(none)" : o.prediction) << '\n';
    }
  }
  const std::size_t only_b = by_line.size();
  if (json) {
    std::cout << nlohmann::json{{"a", a->label}, {"b", b->label}, {"differ", differ},
                                {"same", same}, {"correct_only_in_a", a_better},
                                {"correct_only_in_b", b_better}, {"only_in_a", only_a},
                                {"only_in_b", only_b}}
                     .dump()
              << '\n';
  } else {
    std::cout << differ << " line(s) differ, " << same << " agree; correct only in A: "
              << a_better << ", only in B: " << b_better;
    if (only_a || only_b) std::cout << "; lines only in A: " << only_a << ", only in B: " << only_b;
    std::cout << '\n';
  }
  return differ ? exit_negative : exit_ok;
}

}  // namespace

COTTL_COMMAND("compare", "the instructions whose verdict differs between two evaluation runs",
              run_compare);

}  // namespace cottl::cli

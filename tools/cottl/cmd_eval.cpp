// cottl eval: accuracy of a translator backend on a dataset of `instruction;gold` lines, in the
// layout of the paper's results table; resumable (SQLite), concurrent, with a lifted cache.
// `cottl eval report` builds the table from one or several result databases.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common_backend.hpp"
#include "cottl/eval/dataset.hpp"
#include "cottl/eval/progress_bar.hpp"
#include "cottl/eval/report.hpp"
#include "cottl/eval/runner.hpp"
#include "cottl/eval/scripted.hpp"
#include "cottl/eval/store.hpp"
#include "cottl/eval/summary.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"

namespace cottl::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_interrupt(int) {
  g_stop.store(true);
  // A second Ctrl-C ends the process at once; every committed row is kept anyway.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

int report_error(const char* cmd, const error& e) {
  std::fprintf(stderr, "cottl %s: error: %s\n", cmd, e.what().c_str());
  return exit_error;
}

// Sleeps before every call of the wrapped translator: lets tests kill a run part-way through.
class delayed_translator final : public nlp::translator {
 public:
  delayed_translator(std::unique_ptr<nlp::translator> inner, std::chrono::milliseconds delay)
      : inner_(std::move(inner)), delay_(delay) {}
  std::string_view name() const noexcept override { return inner_->name(); }
  nlp::translation translate(std::string_view instruction) const override {
    std::this_thread::sleep_for(delay_);
    return inner_->translate(instruction);
  }

 private:
  std::unique_ptr<nlp::translator> inner_;
  std::chrono::milliseconds delay_;
};

std::string file_hash(const std::filesystem::path& p);

// The answers of a backend depend on these settings; they are recorded in the database (a
// resumed run must use the same) and are part of every lifted-cache key. Transport settings
// (timeouts, in-flight bound, --record) and the API key are not.
std::string backend_settings(const backend_options& o, const std::string& script_hash) {
  if (!script_hash.empty()) return "script=" + script_hash;
  if (o.backend == "rules") return "backend=rules";
  nlohmann::json j{{"backend", o.backend},         {"model", o.model},
                   {"base_url", o.base_url},       {"samples", o.samples},
                   {"prompt_style", o.prompt_style}, {"no_srl", o.no_srl},
                   {"no_check", o.no_check},       {"strict", o.strict},
                   {"temperature", o.temperature}, {"max_tokens", o.max_tokens},
                   {"seed", o.seed},               {"max_tries", o.max_tries}};
  if (o.backend == "replay") j["replay"] = file_hash(o.replay);
  return j.dump();
}

std::string ablation_of(const backend_options& o) {
  if (o.backend == "rules") return "-";
  std::string a;
  if (o.no_srl) a += "no-srl";
  if (o.no_check) a += a.empty() ? "no-check" : ",no-check";
  return a.empty() ? "full" : a;
}

std::string file_hash(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "-";
  std::ostringstream buf;
  buf << in.rdbuf();
  return eval::hash_hex(eval::fnv1a64(buf.str()));
}

int run_report(const std::vector<std::string>& dbs, const std::string& out_dir, bool json) {
  std::vector<eval::report_entry> entries;
  for (const std::string& path : dbs) {
    auto e = eval::entry_from_db(path);
    if (!e) return report_error("eval report", e.error());
    entries.push_back(std::move(*e));
  }
  if (!out_dir.empty()) {
    if (auto w = eval::write_report(out_dir, entries); !w) return report_error("eval report", w.error());
  }
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : entries) {
      j.push_back({{"backend", e.backend}, {"prompt_style", e.prompt_style},
                   {"ablation", e.ablation}, {"dataset", e.dataset},
                   {"summary", eval::to_json(e.figures)}});
    }
    std::cout << nlohmann::json{{"entries", j}}.dump(-1, ' ', false,
                                                     nlohmann::json::error_handler_t::replace)
              << '\n';
  } else {
    std::cout << eval::markdown_report(entries);
  }
  return exit_ok;
}

int run_eval(int argc, char** argv) {
  CLI::App app{"Evaluate a translator backend on a dataset of 'instruction;gold' lines (split at "
               "the last ';'). A prediction is correct when it is LTL-equivalent to gold. "
               "Results go to a SQLite database, committed row by row: run again with the same "
               "--db after an interruption (Ctrl-C, kill -9) and it resumes.",
               "cottl eval"};
  std::string domain_name, dataset_path, db_path, report_dir;
  backend_options backend;
  std::string script;
  int runs = 3, jobs = 1;
  double rate = 0.0;
  bool json = false, no_cache = false, quiet = false;
  std::size_t limit = 0, check_states = 200'000;
  long long check_ms = 10'000, delay_ms = 0;
  app.add_option("-d,--domain", domain_name, "built-in domain name or path to a domain file");
  app.add_option("--dataset", dataset_path, "the dataset file, one 'instruction;gold' a line");
  add_backend_options(app, backend);
  app.add_option("--runs", runs, "independent runs (mean ± σ over them)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("-j,--jobs", jobs, "concurrent translator calls")
      ->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--rate", rate, "at most this many translator requests per second over all "
                                 "jobs (0: no limit)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--db", db_path, "results database (SQLite); without it results are kept in "
                                  "memory only and the run cannot be resumed");
  app.add_flag("--json", json, "print the summary as one JSON object (the last line)");
  app.add_option("--report", report_dir,
                 "write report.md, results.csv, structures.csv and accuracy.svg into DIR");
  app.add_flag("--no-cache", no_cache, "do not reuse translations of identical lifted "
                                       "instructions (ask the backend for every line)");
  app.add_option("--limit", limit, "evaluate the first N dataset lines only (0: all)")
      ->capture_default_str();
  app.add_option("--check-states", check_states, "state bound per equivalence check")
      ->capture_default_str();
  app.add_option("--check-timeout-ms", check_ms, "time bound per equivalence check")
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "no progress output");
  // Test and experiment hooks, documented in tests/eval/cli_test.cpp: a scripted backend
  // answering from an 'instruction;formula' table, and a sleep before every translator call.
  app.add_option("--script", script)->group("");
  app.add_option("--delay-ms", delay_ms)->group("");

  std::vector<std::string> report_dbs;
  std::string report_out;
  bool report_json = false;
  CLI::App* report = app.add_subcommand(
      "report", "build the results table (Markdown, CSV, SVG) from one or several databases");
  report->add_option("--db", report_dbs, "a results database (repeatable)")->required();
  report->add_option("--out", report_out, "write report.md, results.csv, structures.csv and "
                                          "accuracy.svg into DIR (else print the Markdown)");
  report->add_flag("--json", report_json, "print the entries as one JSON object");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  if (report->parsed()) return run_report(report_dbs, report_out, report_json);
  if (domain_name.empty() || dataset_path.empty()) {
    std::fprintf(stderr, "cottl eval: error: --domain and --dataset are required (see --help)\n");
    return exit_error;
  }

  auto d = nlp::load_domain(domain_name);
  if (!d) return report_error("eval", d.error());
  auto data = eval::load_dataset(dataset_path, d->parse_options(), limit);
  if (!data) return report_error("eval", data.error());
  std::unique_ptr<nlp::translator> translator;
  if (!script.empty()) {
    auto s = eval::scripted_translator::from_file(script, d->parse_options());
    if (!s) return report_error("eval", s.error());
    translator = std::make_unique<eval::scripted_translator>(std::move(*s));
  } else {
    auto t = make_translator(backend, *d);
    if (!t) return report_error("eval", t.error());
    translator = std::move(*t);
  }
  if (delay_ms > 0) {
    translator = std::make_unique<delayed_translator>(std::move(translator),
                                                      std::chrono::milliseconds(delay_ms));
  }
  const std::string backend_name =
      !script.empty() ? "scripted"
                      : backend.model.empty() ? backend.backend : backend.backend + " " + backend.model;
  std::map<std::string, std::string> config{
      {"domain", d->name},
      {"domain_hash", d->source.empty() ? "-" : file_hash(d->source)},
      {"dataset", data->name},
      {"dataset_hash", eval::hash_hex(data->hash)},
      {"backend", backend_name},
      {"backend_settings", backend_settings(backend, script.empty() ? "" : file_hash(script))},
      {"prompt_style", script.empty() && backend.backend != "rules" ? backend.prompt_style : "-"},
      {"ablation", script.empty() ? ablation_of(backend) : "-"},
  };

  auto db = eval::store::open(db_path.empty() ? std::string(":memory:") : db_path);
  if (!db) return report_error("eval", db.error());
  if (auto b = db->bind_config(config); !b) return report_error("eval", b.error());

  std::unique_ptr<nlp::grounder> grounder;
  if (!no_cache) grounder = std::make_unique<nlp::grounder>(*d);
  eval::progress_bar bar(stderr, ::isatty(::fileno(stderr)) != 0);
  eval::run_options options;
  options.runs = runs;
  options.jobs = jobs;
  options.rate = rate;
  options.use_cache = !no_cache;
  options.backend_key = config["backend"] + "|" + config["backend_settings"] + "|" +
                        config["domain_hash"];
  options.style = d->style;
  options.propositions = d->proposition_names();
  options.stop = &g_stop;
  if (!quiet) options.on_progress = [&bar](const eval::progress& p) { bar.update(p); };
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const eval::checker check =
      eval::automata_checker(check_states, std::chrono::milliseconds(check_ms));
  auto stats = eval::run_evaluation(*data, *translator, grounder.get(), *db, check, options);
  if (!quiet) bar.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!stats) return report_error("eval", stats.error());

  auto s = eval::summarize(*data, *db, runs);
  if (!s) return report_error("eval", s.error());
  const nlohmann::json j = [&] {
    nlohmann::json o = eval::to_json(*s);
    o["this_process"] = {{"todo", stats->todo}, {"written", stats->written},
                         {"resumed", stats->resumed}, {"translator_calls", stats->translator_calls},
                         {"cache_hits", stats->cache_hits}, {"interrupted", stats->interrupted}};
    return o;
  }();
  const std::string dumped = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (auto m = db->set_meta("summary", dumped); !m) return report_error("eval", m.error());
  if (!report_dir.empty()) {
    eval::report_entry e{config["backend"], config["prompt_style"], config["ablation"],
                         data->name, *s};
    if (auto w = eval::write_report(report_dir, {e}); !w) return report_error("eval", w.error());
  }
  if (json) {
    std::cout << dumped << '\n';
  } else {
    std::cout << eval::to_text(*s);
    std::cout << "  this process: " << stats->written << " rows written, " << stats->resumed
              << " resumed from the database, " << stats->translator_calls
              << " translator calls, " << stats->cache_hits << " answered by the lifted cache\n";
  }
  std::cout.flush();
  if (stats->interrupted) {
    std::fprintf(stderr,
                 "cottl eval: error: interrupted after %zu of %zu rows; run the same command "
                 "again (same --db) to resume\n",
                 stats->written, stats->todo);
    return exit_error;
  }
  return exit_ok;
}

}  // namespace

COTTL_COMMAND("eval", "accuracy of a backend on a dataset (resumable, cached, paper-style table)",
              run_eval);

}  // namespace cottl::cli

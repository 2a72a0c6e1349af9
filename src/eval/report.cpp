#include "cottl/eval/report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cottl/eval/store.hpp"

namespace cottl::eval {

namespace {

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string xml(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string md(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string csv(std::string_view s) {
  if (s.find_first_of(",\"\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

using row_key = std::tuple<std::string, std::string, std::string>;

row_key key_of(const report_entry& e) { return {e.backend, e.prompt_style, e.ablation}; }

std::vector<std::string> datasets_of(const std::vector<report_entry>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) {
    if (std::find(out.begin(), out.end(), e.dataset) == out.end()) out.push_back(e.dataset);
  }
  return out;
}

std::vector<row_key> rows_of(const std::vector<report_entry>& entries) {
  std::vector<row_key> out;
  for (const auto& e : entries) {
    if (std::find(out.begin(), out.end(), key_of(e)) == out.end()) out.push_back(key_of(e));
  }
  return out;
}

const report_entry* find(const std::vector<report_entry>& entries, const row_key& k,
                         const std::string& dataset) {
  for (const auto& e : entries) {
    if (key_of(e) == k && e.dataset == dataset) return &e;
  }
  return nullptr;
}

constexpr const char* palette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759",
                                   "#76b7b2", "#edc948", "#b07aa1", "#9c755f"};

}  // namespace

std::string percent_cell(double mean, double stddev) {
  return fixed(100.0 * mean, 1) + " ± " + fixed(100.0 * stddev, 1);
}

result<report_entry> entry_from_db(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return fail(errc::not_found, "no such database", path.string());
  COTTL_ASSIGN_OR_RETURN(store db, store::open(path));
  COTTL_ASSIGN_OR_RETURN(const auto config, db.config());
  if (config.empty()) return fail(errc::invalid_input, "not an evaluation database (no configuration)", path.string());
  report_entry e;
  auto get = [&](const char* k, const char* fallback) {
    const auto it = config.find(k);
    return it == config.end() || it->second.empty() ? std::string(fallback) : it->second;
  };
  e.backend = get("backend", "-");
  e.prompt_style = get("prompt_style", "-");
  e.ablation = get("ablation", "-");
  e.dataset = get("dataset", "?");
  // The last `cottl eval` on this database recorded its dataset figures; the rows are
  // re-read so that the report is exactly what the database holds.
  COTTL_ASSIGN_OR_RETURN(const auto saved, db.meta("summary"));
  summary previous;
  if (saved) {
    const auto j = nlohmann::json::parse(*saved, nullptr, false);
    if (!j.is_discarded()) previous = summary_from_json(j);
  }
  const int runs = previous.runs.empty() ? 1 : static_cast<int>(previous.runs.size());
  COTTL_ASSIGN_OR_RETURN(const auto rows, db.rows());
  int max_run = 0;
  for (const auto& r : rows) max_run = std::max(max_run, r.run);
  e.figures = summarize_rows(rows, saved ? runs : std::max(1, max_run), previous.usable);
  e.figures.config = config;
  e.figures.dataset = e.dataset;
  e.figures.lines = previous.lines;
  e.figures.gold_unparseable = previous.gold_unparseable;
  e.figures.malformed = previous.malformed;
  if (!saved) {
    e.figures.complete = false;
    e.figures.usable = 0;
  }
  return e;
}

std::string markdown_report(const std::vector<report_entry>& entries) {
  const auto datasets = datasets_of(entries);
  const auto rows = rows_of(entries);
  std::string out = "# Evaluation results\n\n";
  out += "Accuracy (%) as mean ± σ over runs (sample standard deviation); a prediction is "
         "correct when it is LTL-equivalent to the gold formula. Lines whose gold formula does "
         "not parse are not scored.\n\n";
  out += "| Backend | Prompt style | Ablation |";
  for (const auto& d : datasets) out += " " + md(d) + " |";
  out += "\n|---|---|---|";
  for (std::size_t i = 0; i < datasets.size(); ++i) out += "---:|";
  out += "\n";
  for (const auto& k : rows) {
    out += "| " + md(std::get<0>(k)) + " | " + md(std::get<1>(k)) + " | " + md(std::get<2>(k)) +
           " |";
    for (const auto& d : datasets) {
      const report_entry* e = find(entries, k, d);
      if (!e) {
        out += " – |";
        continue;
      }
      out += " " + percent_cell(e->figures.mean, e->figures.stddev) +
             (e->figures.complete ? "" : " (incomplete)") + " |";
    }
    out += "\n";
  }
  out += "\n## Counts\n\n| Backend | Prompt style | Ablation | Dataset | Runs | Correct | Wrong | "
         "No answer | Undecided | Scored | Gold unparseable | Malformed | Calls saved by cache | "
         "Distinct lifted |\n|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& e : entries) {
    const summary& s = e.figures;
    out += "| " + md(e.backend) + " | " + md(e.prompt_style) + " | " + md(e.ablation) + " | " +
           md(e.dataset) + " | " + std::to_string(s.runs.size()) + " | " +
           std::to_string(s.correct) + " | " + std::to_string(s.wrong) + " | " +
           std::to_string(s.no_answer) + " | " + std::to_string(s.undecided) + " | " +
           std::to_string(s.total) + " | " + std::to_string(s.gold_unparseable) + " | " +
           std::to_string(s.malformed) + " | " + std::to_string(s.cache_saved) + " | " +
           std::to_string(s.distinct_lifted) + " |\n";
  }
  for (const auto& e : entries) {
    const summary& s = e.figures;
    out += "\n## " + md(e.dataset) + " — " + md(e.backend) + " / " + md(e.prompt_style) + " / " +
           md(e.ablation) + "\n\n| Lifted gold structure | Correct | Total | Accuracy |\n"
           "|---|---:|---:|---:|\n";
    for (std::size_t i = 0; i < s.structures.size() && i < 15; ++i) {
      const auto& st = s.structures[i];
      out += "| `" + md(st.shape) + "` | " + std::to_string(st.correct) + " | " +
             std::to_string(st.total) + " | " +
             fixed(st.total ? 100.0 * double(st.correct) / double(st.total) : 0.0, 1) + " |\n";
    }
    if (!s.errors.empty()) out += "\n| Error kind | Count | Example (instruction → prediction, gold) |\n|---|---:|---|\n";
    for (const auto& k : s.errors) {
      std::string ex;
      if (!k.examples.empty()) {
        const auto& x = k.examples.front();
        ex = "line " + std::to_string(x.line) + ": " + md(x.instruction) + " → `" +
             md(x.prediction) + "`, gold `" + md(x.gold) + "`";
      }
      out += "| " + md(k.kind) + " | " + std::to_string(k.count) + " | " + ex + " |\n";
    }
  }
  return out;
}

std::string csv_report(const std::vector<report_entry>& entries) {
  std::string out =
      "backend,prompt_style,ablation,dataset,runs,mean,stddev,accuracy,correct,wrong,no_answer,"
      "undecided,total,gold_unparseable,malformed,cache_saved,distinct_lifted,complete";
  std::size_t max_runs = 0;
  for (const auto& e : entries) max_runs = std::max(max_runs, e.figures.runs.size());
  for (std::size_t r = 1; r <= max_runs; ++r) out += ",run" + std::to_string(r);
  out += "\n";
  for (const auto& e : entries) {
    const summary& s = e.figures;
    out += csv(e.backend) + "," + csv(e.prompt_style) + "," + csv(e.ablation) + "," +
           csv(e.dataset) + "," + std::to_string(s.runs.size()) + "," + fixed(s.mean, 6) + "," +
           fixed(s.stddev, 6) + "," + fixed(s.accuracy, 6) + "," + std::to_string(s.correct) +
           "," + std::to_string(s.wrong) + "," + std::to_string(s.no_answer) + "," +
           std::to_string(s.undecided) + "," + std::to_string(s.total) + "," +
           std::to_string(s.gold_unparseable) + "," + std::to_string(s.malformed) + "," +
           std::to_string(s.cache_saved) + "," + std::to_string(s.distinct_lifted) + "," +
           (s.complete ? "true" : "false");
    for (std::size_t r = 0; r < max_runs; ++r) {
      out += "," + (r < s.runs.size() ? fixed(s.runs[r].accuracy, 6) : std::string());
    }
    out += "\n";
  }
  return out;
}

std::string svg_chart(const std::vector<report_entry>& entries, std::size_t max_structures) {
  const auto datasets = datasets_of(entries);
  const auto rows = rows_of(entries);
  struct bar {
    std::string label;
    double accuracy;
    std::size_t n;
  };
  std::vector<bar> structures;
  for (const auto& e : entries) {
    for (const auto& st : e.figures.structures) {
      structures.push_back({e.dataset + (rows.size() > 1 ? " [" + e.backend + "]" : "") +
                                " · " + st.shape,
                            st.total ? double(st.correct) / double(st.total) : 0.0, st.total});
    }
  }
  std::stable_sort(structures.begin(), structures.end(),
                   [](const bar& a, const bar& b) { return a.n > b.n; });
  if (structures.size() > max_structures) structures.resize(max_structures);

  const double width = 900, left = 60, top = 50, plot_h = 260;
  const double panel2_top = top + plot_h + 110 + 22.0 * static_cast<double>(rows.size());
  const double bar_h = 18, label_w = 430;
  const double height = panel2_top + 40 + (bar_h + 6) * static_cast<double>(structures.size()) + 30;
  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(width, 0) + "\" height=\"" +
       fixed(height, 0) + "\" viewBox=\"0 0 " + fixed(width, 0) + " " + fixed(height, 0) +
       "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + fixed(left, 0) + "\" y=\"28\" font-size=\"16\" font-weight=\"bold\">"
       "Accuracy per dataset (mean ± σ over runs)</text>\n";
  // Panel 1: grouped bars.
  const double plot_w = width - left - 30;
  for (int pct = 0; pct <= 100; pct += 20) {
    const double y = top + plot_h - plot_h * pct / 100.0;
    s += "<line x1=\"" + fixed(left, 1) + "\" y1=\"" + fixed(y, 1) + "\" x2=\"" +
         fixed(left + plot_w, 1) + "\" y2=\"" + fixed(y, 1) + "\" stroke=\"#ddd\"/>\n";
    s += "<text x=\"" + fixed(left - 8, 1) + "\" y=\"" + fixed(y + 4, 1) +
         "\" text-anchor=\"end\">" + std::to_string(pct) + "%</text>\n";
  }
  const double group_w = datasets.empty() ? plot_w : plot_w / static_cast<double>(datasets.size());
  const double bw = std::min(60.0, (group_w * 0.8) / std::max<double>(1, static_cast<double>(rows.size())));
  for (std::size_t d = 0; d < datasets.size(); ++d) {
    const double gx = left + group_w * static_cast<double>(d);
    const double start = gx + (group_w - bw * static_cast<double>(rows.size())) / 2;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const report_entry* e = find(entries, rows[r], datasets[d]);
      if (!e) continue;
      const double m = std::clamp(e->figures.mean, 0.0, 1.0);
      const double sd = e->figures.stddev;
      const double x = start + bw * static_cast<double>(r);
      const double h = plot_h * m;
      s += "<rect x=\"" + fixed(x + 2, 1) + "\" y=\"" + fixed(top + plot_h - h, 1) +
           "\" width=\"" + fixed(bw - 4, 1) + "\" height=\"" + fixed(h, 1) + "\" fill=\"" +
           palette[r % std::size(palette)] + "\"><title>" + xml(datasets[d]) + ": " +
           xml(percent_cell(e->figures.mean, sd)) + "</title></rect>\n";
      if (sd > 0) {
        const double cx = x + bw / 2;
        const double y1 = top + plot_h - plot_h * std::clamp(m + sd, 0.0, 1.0);
        const double y2 = top + plot_h - plot_h * std::clamp(m - sd, 0.0, 1.0);
        s += "<path d=\"M" + fixed(cx, 1) + " " + fixed(y1, 1) + " V" + fixed(y2, 1) + " M" +
             fixed(cx - 5, 1) + " " + fixed(y1, 1) + " H" + fixed(cx + 5, 1) + " M" +
             fixed(cx - 5, 1) + " " + fixed(y2, 1) + " H" + fixed(cx + 5, 1) +
             "\" stroke=\"black\" fill=\"none\"/>\n";
      }
      s += "<text x=\"" + fixed(x + bw / 2, 1) + "\" y=\"" + fixed(top + plot_h - h - 6, 1) +
           "\" text-anchor=\"middle\" font-size=\"11\">" + fixed(100.0 * m, 1) + "</text>\n";
    }
    s += "<text x=\"" + fixed(gx + group_w / 2, 1) + "\" y=\"" + fixed(top + plot_h + 20, 1) +
         "\" text-anchor=\"middle\" font-weight=\"bold\">" + xml(datasets[d]) + "</text>\n";
  }
  s += "<line x1=\"" + fixed(left, 1) + "\" y1=\"" + fixed(top + plot_h, 1) + "\" x2=\"" +
       fixed(left + plot_w, 1) + "\" y2=\"" + fixed(top + plot_h, 1) + "\" stroke=\"black\"/>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = top + plot_h + 44 + 22.0 * static_cast<double>(r);
    s += "<rect x=\"" + fixed(left, 1) + "\" y=\"" + fixed(y - 11, 1) +
         "\" width=\"14\" height=\"14\" fill=\"" + palette[r % std::size(palette)] + "\"/>\n";
    s += "<text x=\"" + fixed(left + 20, 1) + "\" y=\"" + fixed(y, 1) + "\">" +
         xml(std::get<0>(rows[r]) + " / " + std::get<1>(rows[r]) + " / " + std::get<2>(rows[r])) +
         "</text>\n";
  }
  // Panel 2: horizontal bars per structure.
  s += "<text x=\"" + fixed(left, 0) + "\" y=\"" + fixed(panel2_top, 1) +
       "\" font-size=\"16\" font-weight=\"bold\">Accuracy per lifted gold structure (most "
       "frequent, all runs)</text>\n";
  const double bx = left + label_w, bmax = width - bx - 140;
  for (std::size_t i = 0; i < structures.size(); ++i) {
    const double y = panel2_top + 20 + (bar_h + 6) * static_cast<double>(i);
    std::string label = structures[i].label;
    if (label.size() > 62) label = label.substr(0, 59) + "...";
    s += "<text x=\"" + fixed(bx - 8, 1) + "\" y=\"" + fixed(y + 13, 1) +
         "\" text-anchor=\"end\" font-family=\"monospace\" font-size=\"11\">" + xml(label) +
         "<title>" + xml(structures[i].label) + "</title></text>\n";
    s += "<rect x=\"" + fixed(bx, 1) + "\" y=\"" + fixed(y, 1) + "\" width=\"" + fixed(bmax, 1) +
         "\" height=\"" + fixed(bar_h, 1) + "\" fill=\"#eee\"/>\n";
    s += "<rect x=\"" + fixed(bx, 1) + "\" y=\"" + fixed(y, 1) + "\" width=\"" +
         fixed(bmax * structures[i].accuracy, 1) + "\" height=\"" + fixed(bar_h, 1) +
         "\" fill=\"#4e79a7\"/>\n";
    s += "<text x=\"" + fixed(bx + bmax + 6, 1) + "\" y=\"" + fixed(y + 13, 1) + "\">" +
         fixed(100.0 * structures[i].accuracy, 1) + "% (n=" + std::to_string(structures[i].n) +
         ")</text>\n";
  }
  s += "</svg>\n";
  return s;
}

result<void> write_atomically(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path tmp =
      path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return fail(errc::io, std::string("cannot write: ") + std::strerror(errno), tmp.string());
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) return fail(errc::io, "write failed", tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return fail(errc::io, "cannot rename into place", path.string());
  }
  return {};
}

result<void> write_report(const std::filesystem::path& dir, const std::vector<report_entry>& entries) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return fail(errc::io, "cannot create directory: " + ec.message(), dir.string());
  COTTL_RETURN_IF_ERROR(write_atomically(dir / "report.md", markdown_report(entries)));
  COTTL_RETURN_IF_ERROR(write_atomically(dir / "results.csv", csv_report(entries)));
  std::string structures = "backend,prompt_style,ablation,dataset,structure,correct,total,accuracy\n";
  for (const auto& e : entries) {
    for (const auto& st : e.figures.structures) {
      structures += csv(e.backend) + "," + csv(e.prompt_style) + "," + csv(e.ablation) + "," +
                    csv(e.dataset) + "," + csv(st.shape) + "," + std::to_string(st.correct) + "," +
                    std::to_string(st.total) + "," +
                    fixed(st.total ? double(st.correct) / double(st.total) : 0.0, 6) + "\n";
    }
  }
  COTTL_RETURN_IF_ERROR(write_atomically(dir / "structures.csv", structures));
  return write_atomically(dir / "accuracy.svg", svg_chart(entries));
}

}  // namespace cottl::eval

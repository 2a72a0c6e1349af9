#include "cottl/eval/store.hpp"

#include <sqlite3.h>

#include <utility>

namespace cottl::eval {

namespace {

constexpr const char* schema = R"sql(
CREATE TABLE IF NOT EXISTS config (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS results (
  run INTEGER NOT NULL, line INTEGER NOT NULL,
  instruction TEXT NOT NULL, gold TEXT NOT NULL, structure TEXT NOT NULL,
  prediction TEXT NOT NULL, reasoning TEXT NOT NULL, verdict TEXT NOT NULL,
  error_kind TEXT NOT NULL, failure TEXT NOT NULL, lifted TEXT NOT NULL,
  cached INTEGER NOT NULL, requests INTEGER NOT NULL, prompt_tokens INTEGER NOT NULL,
  completion_tokens INTEGER NOT NULL, latency_ms REAL NOT NULL,
  PRIMARY KEY (run, line));
CREATE TABLE IF NOT EXISTS cache (
  key TEXT NOT NULL, run INTEGER NOT NULL, shape TEXT NOT NULL, reasoning TEXT NOT NULL,
  source_line INTEGER NOT NULL, PRIMARY KEY (key, run));
)sql";

// A prepared statement that finalizes itself.
class statement {
 public:
  statement(sqlite3* db, const char* sql) { rc_ = sqlite3_prepare_v2(db, sql, -1, &s_, nullptr); }
  ~statement() { sqlite3_finalize(s_); }
  statement(const statement&) = delete;
  statement& operator=(const statement&) = delete;
  [[nodiscard]] bool ok() const { return rc_ == SQLITE_OK; }
  void bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void bind(int i, long long v) { sqlite3_bind_int64(s_, i, v); }
  void bind(int i, double v) { sqlite3_bind_double(s_, i, v); }
  int step() { return sqlite3_step(s_); }
  [[nodiscard]] std::string text(int i) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s_, i));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(s_, i))) : "";
  }
  [[nodiscard]] long long integer(int i) const { return sqlite3_column_int64(s_, i); }
  [[nodiscard]] double real(int i) const { return sqlite3_column_double(s_, i); }

 private:
  sqlite3_stmt* s_ = nullptr;
  int rc_ = SQLITE_ERROR;
};

}  // namespace

struct store::impl {
  sqlite3* db = nullptr;
  std::string path;
  ~impl() {
    if (db) sqlite3_close_v2(db);
  }
  [[nodiscard]] tl::unexpected<error> sql_error(const std::string& what) const {
    return fail(errc::io, what + ": " + sqlite3_errmsg(db), path);
  }
  [[nodiscard]] result<void> exec(const char* sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
      std::string m = message ? message : "unknown error";
      sqlite3_free(message);
      return fail(errc::io, "database: " + m, path);
    }
    return {};
  }
};

store::store(std::unique_ptr<impl> p) : impl_(std::move(p)) {}
store::store(store&&) noexcept = default;
store& store::operator=(store&&) noexcept = default;
store::~store() = default;

const std::string& store::path() const noexcept { return impl_->path; }

result<store> store::open(const std::filesystem::path& path) {
  auto p = std::make_unique<impl>();
  p->path = path.string();
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(p->path.c_str(), &p->db, flags, nullptr) != SQLITE_OK) {
    std::string m = p->db ? sqlite3_errmsg(p->db) : "out of memory";
    return fail(errc::io, "cannot open database: " + m, p->path);
  }
  sqlite3_busy_timeout(p->db, 10'000);
  // WAL with synchronous=NORMAL: a committed row survives the process being killed (only an
  // operating-system crash could lose the last commits).
  if (p->path != ":memory:") COTTL_RETURN_IF_ERROR(p->exec("PRAGMA journal_mode=WAL;"));
  COTTL_RETURN_IF_ERROR(p->exec("PRAGMA synchronous=NORMAL;"));
  COTTL_RETURN_IF_ERROR(p->exec(schema));
  return store(std::move(p));
}

result<std::map<std::string, std::string>> store::config() const {
  statement s(impl_->db, "SELECT key, value FROM config");
  if (!s.ok()) return impl_->sql_error("reading config");
  std::map<std::string, std::string> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) out[s.text(0)] = s.text(1);
  if (rc != SQLITE_DONE) return impl_->sql_error("reading config");
  return out;
}

result<void> store::bind_config(const std::map<std::string, std::string>& config) {
  COTTL_ASSIGN_OR_RETURN(auto stored, this->config());
  if (!stored.empty()) {
    for (const auto& [key, value] : config) {
      const auto it = stored.find(key);
      const std::string old = it == stored.end() ? "(none)" : it->second;
      if (old != value) {
        return fail(errc::invalid_input,
                    "this database holds an evaluation with " + key + " = '" + old +
                        "', this run has " + key + " = '" + value +
                        "'; refusing to resume (use another --db, or delete this one)",
                    impl_->path);
      }
    }
    return {};
  }
  COTTL_RETURN_IF_ERROR(impl_->exec("BEGIN IMMEDIATE;"));
  for (const auto& [key, value] : config) {
    statement s(impl_->db, "INSERT INTO config (key, value) VALUES (?1, ?2)");
    s.bind(1, key);
    s.bind(2, value);
    if (!s.ok() || s.step() != SQLITE_DONE) {
      auto e = impl_->sql_error("writing config");
      (void)impl_->exec("ROLLBACK;");
      return e;
    }
  }
  return impl_->exec("COMMIT;");
}

result<void> store::set_meta(const std::string& key, const std::string& value) {
  statement s(impl_->db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  s.bind(1, key);
  s.bind(2, value);
  if (!s.ok() || s.step() != SQLITE_DONE) return impl_->sql_error("writing meta");
  return {};
}

result<std::optional<std::string>> store::meta(const std::string& key) const {
  statement s(impl_->db, "SELECT value FROM meta WHERE key = ?1");
  s.bind(1, key);
  if (!s.ok()) return impl_->sql_error("reading meta");
  const int rc = s.step();
  if (rc == SQLITE_ROW) return std::optional<std::string>(s.text(0));
  if (rc != SQLITE_DONE) return impl_->sql_error("reading meta");
  return std::optional<std::string>();
}

result<bool> store::put(const result_row& r) {
  statement s(impl_->db,
              "INSERT OR IGNORE INTO results (run, line, instruction, gold, structure, prediction,"
              " reasoning, verdict, error_kind, failure, lifted, cached, requests, prompt_tokens,"
              " completion_tokens, latency_ms) VALUES"
              " (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16)");
  if (!s.ok()) return impl_->sql_error("writing a result");
  s.bind(1, static_cast<long long>(r.run));
  s.bind(2, static_cast<long long>(r.line));
  s.bind(3, r.instruction);
  s.bind(4, r.gold);
  s.bind(5, r.structure);
  s.bind(6, r.prediction);
  s.bind(7, r.reasoning);
  s.bind(8, r.verdict);
  s.bind(9, r.error_kind);
  s.bind(10, r.failure);
  s.bind(11, r.lifted);
  s.bind(12, static_cast<long long>(r.cached ? 1 : 0));
  s.bind(13, static_cast<long long>(r.requests));
  s.bind(14, static_cast<long long>(r.prompt_tokens));
  s.bind(15, static_cast<long long>(r.completion_tokens));
  s.bind(16, r.latency_ms);
  if (s.step() != SQLITE_DONE) return impl_->sql_error("writing a result");
  return sqlite3_changes(impl_->db) == 1;
}

result<bool> store::put(const result_row& row, const cache_entry& seeded) {
  COTTL_RETURN_IF_ERROR(impl_->exec("BEGIN IMMEDIATE;"));
  result<void> c = put_cache(seeded);
  result<bool> r = c ? put(row) : result<bool>(tl::unexpected(c.error()));
  if (!r) {
    (void)impl_->exec("ROLLBACK;");
    return r;
  }
  COTTL_RETURN_IF_ERROR(impl_->exec("COMMIT;"));
  return r;
}

result<std::vector<result_row>> store::rows(int run) const {
  statement s(impl_->db,
              "SELECT run, line, instruction, gold, structure, prediction, reasoning, verdict,"
              " error_kind, failure, lifted, cached, requests, prompt_tokens, completion_tokens,"
              " latency_ms FROM results WHERE (?1 = 0 OR run = ?1) ORDER BY run, line");
  if (!s.ok()) return impl_->sql_error("reading results");
  s.bind(1, static_cast<long long>(run));
  std::vector<result_row> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) {
    result_row r;
    r.run = static_cast<int>(s.integer(0));
    r.line = static_cast<std::size_t>(s.integer(1));
    r.instruction = s.text(2);
    r.gold = s.text(3);
    r.structure = s.text(4);
    r.prediction = s.text(5);
    r.reasoning = s.text(6);
    r.verdict = s.text(7);
    r.error_kind = s.text(8);
    r.failure = s.text(9);
    r.lifted = s.text(10);
    r.cached = s.integer(11) != 0;
    r.requests = static_cast<std::size_t>(s.integer(12));
    r.prompt_tokens = static_cast<std::size_t>(s.integer(13));
    r.completion_tokens = static_cast<std::size_t>(s.integer(14));
    r.latency_ms = s.real(15);
    out.push_back(std::move(r));
  }
  if (rc != SQLITE_DONE) return impl_->sql_error("reading results");
  return out;
}

result<std::set<std::pair<int, std::size_t>>> store::done() const {
  statement s(impl_->db, "SELECT run, line FROM results");
  if (!s.ok()) return impl_->sql_error("reading results");
  std::set<std::pair<int, std::size_t>> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) {
    out.emplace(static_cast<int>(s.integer(0)), static_cast<std::size_t>(s.integer(1)));
  }
  if (rc != SQLITE_DONE) return impl_->sql_error("reading results");
  return out;
}

result<std::size_t> store::row_count() const {
  statement s(impl_->db, "SELECT COUNT(*) FROM results");
  if (!s.ok() || s.step() != SQLITE_ROW) return impl_->sql_error("counting results");
  return static_cast<std::size_t>(s.integer(0));
}

result<void> store::put_cache(const cache_entry& e) {
  statement s(impl_->db,
              "INSERT OR IGNORE INTO cache (key, run, shape, reasoning, source_line)"
              " VALUES (?1, ?2, ?3, ?4, ?5)");
  if (!s.ok()) return impl_->sql_error("writing the cache");
  s.bind(1, e.key);
  s.bind(2, static_cast<long long>(e.run));
  s.bind(3, e.shape);
  s.bind(4, e.reasoning);
  s.bind(5, static_cast<long long>(e.source_line));
  if (s.step() != SQLITE_DONE) return impl_->sql_error("writing the cache");
  return {};
}

result<std::vector<cache_entry>> store::cache_entries() const {
  statement s(impl_->db, "SELECT key, run, shape, reasoning, source_line FROM cache");
  if (!s.ok()) return impl_->sql_error("reading the cache");
  std::vector<cache_entry> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) {
    out.push_back({s.text(0), static_cast<int>(s.integer(1)), s.text(2), s.text(3),
                   static_cast<std::size_t>(s.integer(4))});
  }
  if (rc != SQLITE_DONE) return impl_->sql_error("reading the cache");
  return out;
}

}  // namespace cottl::eval

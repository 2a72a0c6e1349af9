// The replay backend (answers from a JSONL recording) and the recorder that writes one.

#include "cottl/llm/replay.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "cottl/base/text.hpp"

namespace cottl::llm {

namespace {

class replay_backend final : public backend {
 public:
  explicit replay_backend(std::map<std::string, std::vector<response>> by_hash)
      : by_hash_(std::move(by_hash)) {}

  std::string_view name() const noexcept override { return "replay"; }

  result<response> complete(const request& r) const override {
    const std::string h = request_hash(r);
    std::lock_guard lock(m_);
    const auto it = by_hash_.find(h);
    if (it == by_hash_.end())
      return fail(errc::not_found, "the recording has no exchange for this request (hash " + h + ")");
    std::size_t& used = cursor_[h];
    if (used >= it->second.size())
      return fail(errc::not_found, "the recording has only " + std::to_string(it->second.size()) +
                                       " exchange(s) for this request (hash " + h + ")");
    return it->second[used++];
  }

 private:
  std::map<std::string, std::vector<response>> by_hash_;
  mutable std::mutex m_;
  mutable std::map<std::string, std::size_t> cursor_;
};

class recording_backend final : public backend {
 public:
  recording_backend(std::unique_ptr<backend> inner, std::filesystem::path file, std::FILE* out)
      : inner_(std::move(inner)), file_(std::move(file)), partial_(partial_path(file_)), out_(out) {}

  ~recording_backend() override { (void)finish(); }

  static std::filesystem::path partial_path(const std::filesystem::path& f) {
    return std::filesystem::path(f.string() + ".partial");
  }

  std::string_view name() const noexcept override { return inner_->name(); }

  result<response> complete(const request& r) const override {
    auto got = inner_->complete(r);
    if (!got) return got;
    nlohmann::json line = {{"hash", request_hash(r)}, {"request", request_body(r)},
                           {"response", response_to_json(*got)}};
    const std::string text = line.dump() + "\n";
    std::lock_guard lock(m_);
    if (out_ != nullptr &&
        (std::fwrite(text.data(), 1, text.size(), out_) != text.size() || std::fflush(out_) != 0))
      write_failed_ = true;
    return got;
  }

  result<void> finish() {
    std::lock_guard lock(m_);
    if (out_ == nullptr) return {};
    const bool closed = std::fclose(out_) == 0;
    out_ = nullptr;
    if (!closed || write_failed_)
      return fail(errc::io, "could not write the recording; the exchanges so far are in " +
                                partial_.string(), file_.string());
    std::error_code ec;
    std::filesystem::rename(partial_, file_, ec);
    if (ec) return fail(errc::io, "cannot rename " + partial_.string() + ": " + ec.message(), file_.string());
    return {};
  }

 private:
  std::unique_ptr<backend> inner_;
  std::filesystem::path file_;
  std::filesystem::path partial_;
  mutable std::mutex m_;
  mutable std::FILE* out_ = nullptr;
  mutable bool write_failed_ = false;
};

}  // namespace

result<std::unique_ptr<backend>> make_replay_backend(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(errc::io, "cannot open the recording", file.string());
  std::map<std::string, std::vector<response>> by_hash;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = file.string() + ":" + std::to_string(number);
    if (trim(line).empty()) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return fail(errc::parse, "not a JSON object", where);
    if (!j.contains("hash") || !j["hash"].is_string())
      return fail(errc::parse, "an exchange needs a \"hash\" string", where);
    if (!j.contains("response")) return fail(errc::parse, "an exchange needs a \"response\"", where);
    auto r = response_from_json(j["response"]);
    if (!r) return fail(errc::parse, r.error().message, where);
    by_hash[j["hash"].get<std::string>()].push_back(std::move(*r));
  }
  if (in.bad()) return fail(errc::io, "read error", file.string());
  return std::make_unique<replay_backend>(std::move(by_hash));
}

result<std::unique_ptr<backend>> make_recording_backend(std::unique_ptr<backend> inner,
                                                        const std::filesystem::path& file) {
  const auto partial = recording_backend::partial_path(file);
  std::FILE* out = std::fopen(partial.string().c_str(), "wb");
  if (out == nullptr) return fail(errc::io, "cannot create " + partial.string(), file.string());
  return std::make_unique<recording_backend>(std::move(inner), file, out);
}

result<void> finish_recording(backend& b) {
  if (auto* rec = dynamic_cast<recording_backend*>(&b)) return rec->finish();
  return {};
}

}  // namespace cottl::llm

#pragma once
// A scripted translator for tests and experiments: answers come from a table
// `instruction;answer` (answer "!message" means the backend fails with that message), with an
// optional delay per call. It is how the evaluator is tested without a model.

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "cottl/base/error.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/nlp/translation.hpp"

namespace cottl::eval {

class scripted_translator final : public nlp::translator {
 public:
  /// `answers`: instruction -> formula text in `syntax` ("!msg" for a failure). Instructions
  /// absent from the table fail with errc::not_found.
  scripted_translator(std::map<std::string, std::string, std::less<>> answers,
                      ltl::parse_options syntax, std::chrono::milliseconds delay = {});

  /// Reads `instruction;answer` lines (split at the last ';'); errors name file:line.
  [[nodiscard]] static result<scripted_translator> from_file(const std::filesystem::path& path,
                                                             ltl::parse_options syntax,
                                                             std::chrono::milliseconds delay = {});

  [[nodiscard]] std::string_view name() const noexcept override { return "scripted"; }
  [[nodiscard]] nlp::translation translate(std::string_view instruction) const override;

  /// Number of translate calls so far (thread-safe).
  [[nodiscard]] std::size_t calls() const noexcept { return calls_.load(); }

  scripted_translator(scripted_translator&& other) noexcept;

 private:
  std::map<std::string, std::string, std::less<>> answers_;
  ltl::parse_options syntax_;
  std::chrono::milliseconds delay_;
  mutable std::atomic<std::size_t> calls_{0};
};

}  // namespace cottl::eval

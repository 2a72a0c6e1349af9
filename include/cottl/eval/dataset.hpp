#pragma once
// Evaluation datasets: one `instruction;gold` pair a line, split at the last ';'. Lines whose
// gold formula does not parse, and lines without a separator, are kept and reported apart.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::eval {

/// Why a dataset line cannot be scored.
enum class line_status : std::uint8_t {
  usable,           ///< instruction and gold formula both present, gold parses
  malformed,        ///< no ';' separator, or an empty instruction or gold part
  gold_unparseable, ///< the gold formula does not parse in the domain's syntax
};

[[nodiscard]] const char* to_string(line_status s) noexcept;

struct dataset_item {
  std::size_t line = 0;       ///< 1-based line number in the file
  std::string instruction;    ///< trimmed
  std::string gold_text;      ///< trimmed, as written
  ltl::formula gold;          ///< null unless `status == usable`
  line_status status = line_status::usable;
  std::string problem;        ///< for unusable lines: "column 12: unexpected 's'" or similar
};

struct dataset {
  std::string name;            ///< the file stem ("clean_up")
  std::string path;
  std::uint64_t hash = 0;      ///< FNV-1a 64 of the file bytes (detects a changed file)
  std::vector<dataset_item> items;  ///< every non-blank line, in file order

  [[nodiscard]] std::size_t count(line_status s) const noexcept;
};

/// Parses dataset text; blank (white-space only) lines are skipped, every other line becomes an
/// item. Never fails on a bad line (it is marked instead); `limit` > 0 keeps the first `limit`
/// items. Errors only for invalid UTF-8 (naming `name:line`).
[[nodiscard]] result<dataset> parse_dataset(std::string_view text, std::string_view name,
                                            const ltl::parse_options& gold_syntax,
                                            std::size_t limit = 0);

/// Reads and parses a dataset file; errors name the file.
[[nodiscard]] result<dataset> load_dataset(const std::filesystem::path& path,
                                           const ltl::parse_options& gold_syntax,
                                           std::size_t limit = 0);

/// FNV-1a 64-bit hash of bytes, as 16 lowercase hex digits.
[[nodiscard]] std::string hash_hex(std::uint64_t h);
[[nodiscard]] std::uint64_t fnv1a64(std::string_view bytes) noexcept;

}  // namespace cottl::eval

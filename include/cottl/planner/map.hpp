#pragma once
// A map for planning: regions labelled with propositions, moves between them with costs, and a
// start region. Loaded from TOML (the format is described in data/maps/README.md).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/lasso.hpp"

namespace cottl::planner {

/// One place the robot can be in. The letter of an instant spent there is `propositions`.
struct region {
  std::string id;                         ///< unique key, used by moves, plans and JSON
  std::string name{};                     ///< for pictures and text ("" = use id)
  ltl::letter propositions{};             ///< true while the robot is here
  std::string floor{};                    ///< drawing band ("" = no floor)
  std::optional<double> x{}, y{};         ///< drawing position (both or none)

  [[nodiscard]] const std::string& label() const noexcept { return name.empty() ? id : name; }
};

/// A move from one region to another (both directions unless `directed`).
struct move {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  double cost = 1.0;  ///< non-negative
  bool directed = false;
};

/// One outgoing step of the adjacency list.
struct arc {
  std::uint32_t to = 0;
  double cost = 1.0;
};

/// A map. Build with `parse_map`/`load_map`, or fill `regions`, `moves`, `start` and call
/// `finish()` (which builds `out` and checks the moves).
struct map {
  std::string name;
  std::vector<region> regions;
  std::vector<move> moves;  ///< as written in the file
  std::uint32_t start = 0;
  std::vector<std::vector<arc>> out;  ///< out[r]: the moves leaving r (undirected ones both ways)
  std::filesystem::path source;       ///< "" for an in-memory map

  /// The region index of `id`, or nullopt.
  [[nodiscard]] std::optional<std::uint32_t> find(std::string_view id) const;
  /// Rebuilds `out` from `moves`. Errors (invalid_input): a move naming a region index out of
  /// range, a negative or non-finite cost, a start out of range.
  [[nodiscard]] result<void> finish();
  /// Every proposition some region has, sorted.
  [[nodiscard]] std::vector<std::string> propositions() const;
};

/// Parses a map from TOML text. Errors name `source_name` and the line: TOML syntax, a missing
/// or unknown `start`, a duplicate region id, a move to an unknown region, a negative cost, an
/// unknown key, a wrongly typed value.
[[nodiscard]] result<map> parse_map(std::string_view toml_text, std::string_view source_name);

/// `--map NAME|PATH`: a built-in map (data/maps/NAME.toml) by name, else a file path.
[[nodiscard]] result<map> load_map(std::string_view name_or_path);

/// The names of the built-in maps, sorted.
[[nodiscard]] std::vector<std::string> builtin_maps();

/// A `width` × `height` 4-connected grid (cost 1 per move), regions `c<x>_<y>` labelled with
/// no propositions; start at c0_0. For tests and benchmarks; label cells with `label`.
[[nodiscard]] map grid_map(std::uint32_t width, std::uint32_t height);

/// Adds proposition `p` to the grid cell (x, y) of a map made by `grid_map`.
void label(map& grid, std::uint32_t x, std::uint32_t y, std::string_view p);

}  // namespace cottl::planner

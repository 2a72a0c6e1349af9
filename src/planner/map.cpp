#include "cottl/planner/map.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <unordered_map>

#include <toml++/toml.h>

#include "cottl/base/paths.hpp"
#include "cottl/base/text.hpp"

namespace cottl::planner {

namespace {

std::string place(std::string_view source, const toml::source_region& region) {
  std::string out(source);
  if (region.begin.line > 0) out += ':' + std::to_string(region.begin.line);
  return out;
}

tl::unexpected<error> bad(std::string_view source, const toml::node& where, std::string message) {
  return fail(errc::invalid_input, std::move(message), place(source, where.source()));
}

using key_set = std::set<std::string, std::less<>>;
const key_set known_top = {"name", "description", "start", "region", "move"};
const key_set known_region = {"id", "name", "propositions", "floor", "x", "y"};
const key_set known_move = {"from", "to", "cost", "directed"};

// A misspelt key ("proposition" for "propositions") would otherwise be silently ignored.
result<void> check_keys(std::string_view source, const toml::table& table, const key_set& known,
                        std::string_view what) {
  for (const auto& [key, value] : table) {
    if (!known.contains(key.str())) {
      return fail(errc::invalid_input,
                  "unknown key '" + std::string(key.str()) + "' in " + std::string(what),
                  place(source, key.source()));
    }
  }
  return {};
}

result<std::string> get_string(std::string_view source, const toml::table& table,
                               std::string_view key, std::string_view what, bool required) {
  const toml::node* node = table.get(key);
  if (node == nullptr) {
    if (!required) return std::string();
    return bad(source, table, std::string(what) + " has no '" + std::string(key) + "'");
  }
  const auto* value = node->as_string();
  if (value == nullptr) {
    return bad(source, *node,
               "'" + std::string(key) + "' of " + std::string(what) + " must be a string");
  }
  if (required && trim(value->get()).empty()) {
    return bad(source, *node, "'" + std::string(key) + "' of " + std::string(what) + " is empty");
  }
  return std::string(value->get());
}

result<std::optional<double>> get_number(std::string_view source, const toml::table& table,
                                         std::string_view key, std::string_view what) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return std::optional<double>();
  if (const auto* i = node->as_integer()) return std::optional<double>(double(i->get()));
  if (const auto* f = node->as_floating_point()) {
    if (!std::isfinite(f->get())) {
      return bad(source, *node, "'" + std::string(key) + "' of " + std::string(what) +
                                    " must be a finite number");
    }
    return std::optional<double>(f->get());
  }
  return bad(source, *node,
             "'" + std::string(key) + "' of " + std::string(what) + " must be a number");
}

result<region> parse_region(std::string_view source, const toml::table& t, std::size_t index) {
  const std::string what = "region " + std::to_string(index + 1);
  COTTL_RETURN_IF_ERROR(check_keys(source, t, known_region, what));
  region r;
  COTTL_ASSIGN_OR_RETURN(r.id, get_string(source, t, "id", what, true));
  if (r.id != trim(r.id)) return bad(source, t, what + ": id '" + r.id + "' has surrounding spaces");
  COTTL_ASSIGN_OR_RETURN(r.name, get_string(source, t, "name", what, false));
  COTTL_ASSIGN_OR_RETURN(r.floor, get_string(source, t, "floor", what, false));
  if (const toml::node* props = t.get("propositions")) {
    const auto* array = props->as_array();
    if (array == nullptr) {
      return bad(source, *props, "'propositions' of region '" + r.id + "' must be an array");
    }
    for (const toml::node& p : *array) {
      const auto* s = p.as_string();
      if (s == nullptr || trim(s->get()).empty()) {
        return bad(source, p, "propositions of region '" + r.id + "' must be non-empty strings");
      }
      r.propositions.insert(std::string(s->get()));
    }
  }
  COTTL_ASSIGN_OR_RETURN(r.x, get_number(source, t, "x", "region '" + r.id + "'"));
  COTTL_ASSIGN_OR_RETURN(r.y, get_number(source, t, "y", "region '" + r.id + "'"));
  if (r.x.has_value() != r.y.has_value()) {
    return bad(source, t, "region '" + r.id + "' has only one of 'x' and 'y'");
  }
  return r;
}

result<map> parse_root(std::string_view source, const toml::table& root) {
  COTTL_RETURN_IF_ERROR(check_keys(source, root, known_top, "the map"));
  map m;
  m.name = root["name"].value_or(std::string());

  const toml::node* regions = root.get("region");
  if (regions == nullptr || regions->as_array() == nullptr || regions->as_array()->empty()) {
    return fail(errc::invalid_input, "the map has no [[region]]", std::string(source));
  }
  std::unordered_map<std::string, std::uint32_t> index;
  std::size_t i = 0;
  for (const toml::node& node : *regions->as_array()) {
    const auto* t = node.as_table();
    if (t == nullptr) return bad(source, node, "each 'region' must be a table ([[region]])");
    COTTL_ASSIGN_OR_RETURN(region r, parse_region(source, *t, i));
    if (index.contains(r.id)) {
      const region& first = m.regions[index[r.id]];
      (void)first;
      return bad(source, *t, "duplicate region id '" + r.id + "'");
    }
    index.emplace(r.id, static_cast<std::uint32_t>(m.regions.size()));
    m.regions.push_back(std::move(r));
    ++i;
  }

  const toml::node* start = root.get("start");
  if (start == nullptr) {
    return fail(errc::invalid_input, "the map has no 'start' (the id of the start region)",
                std::string(source));
  }
  const auto* start_id = start->as_string();
  if (start_id == nullptr) return bad(source, *start, "'start' must be a region id (a string)");
  const auto found = index.find(std::string(start_id->get()));
  if (found == index.end()) {
    return bad(source, *start, "'start' names unknown region '" + std::string(start_id->get()) + "'");
  }
  m.start = found->second;

  if (const toml::node* moves = root.get("move")) {
    const auto* array = moves->as_array();
    if (array == nullptr) return bad(source, *moves, "'move' must be an array of tables ([[move]])");
    std::size_t k = 0;
    for (const toml::node& node : *array) {
      ++k;
      const auto* t = node.as_table();
      if (t == nullptr) return bad(source, node, "each 'move' must be a table ([[move]])");
      const std::string what = "move " + std::to_string(k);
      COTTL_RETURN_IF_ERROR(check_keys(source, *t, known_move, what));
      COTTL_ASSIGN_OR_RETURN(std::string from, get_string(source, *t, "from", what, true));
      COTTL_ASSIGN_OR_RETURN(std::string to, get_string(source, *t, "to", what, true));
      move mv;
      for (const auto& [key, target] : {std::pair{&from, &mv.from}, std::pair{&to, &mv.to}}) {
        const auto it = index.find(*key);
        if (it == index.end()) {
          return bad(source, *t, what + " names unknown region '" + *key + "'");
        }
        *target = it->second;
      }
      COTTL_ASSIGN_OR_RETURN(std::optional<double> cost, get_number(source, *t, "cost", what));
      if (cost.has_value()) {
        if (*cost < 0) {
          return bad(source, *t->get("cost"),
                     what + " (" + from + " -> " + to + ") has a negative cost");
        }
        mv.cost = *cost;
      }
      if (const toml::node* d = t->get("directed")) {
        const auto* b = d->as_boolean();
        if (b == nullptr) return bad(source, *d, "'directed' of " + what + " must be true or false");
        mv.directed = b->get();
      }
      m.moves.push_back(mv);
    }
  }
  COTTL_RETURN_IF_ERROR(m.finish());
  return m;
}

}  // namespace

std::optional<std::uint32_t> map::find(std::string_view id) const {
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (regions[i].id == id) return static_cast<std::uint32_t>(i);
  }
  return std::nullopt;
}

result<void> map::finish() {
  const std::size_t n = regions.size();
  if (n == 0) return fail(errc::invalid_input, "the map has no regions");
  if (start >= n) return fail(errc::invalid_input, "the start region is out of range");
  out.assign(n, {});
  for (const move& mv : moves) {
    if (mv.from >= n || mv.to >= n) return fail(errc::invalid_input, "a move names no region");
    if (!(mv.cost >= 0) || !std::isfinite(mv.cost)) {
      return fail(errc::invalid_input, "move " + regions[mv.from].id + " -> " +
                                           regions[mv.to].id + " has a negative cost");
    }
    out[mv.from].push_back({mv.to, mv.cost});
    if (!mv.directed && mv.from != mv.to) out[mv.to].push_back({mv.from, mv.cost});
  }
  return {};
}

std::vector<std::string> map::propositions() const {
  std::set<std::string> all;
  for (const region& r : regions) all.insert(r.propositions.begin(), r.propositions.end());
  return {all.begin(), all.end()};
}

result<map> parse_map(std::string_view toml_text, std::string_view source_name) {
#if TOML_EXCEPTIONS
  try {
    const toml::table root = toml::parse(toml_text, source_name);
    return parse_root(source_name, root);
  } catch (const toml::parse_error& err) {
    return fail(errc::parse, std::string(err.description()), place(source_name, err.source()));
  }
#else
  toml::parse_result parsed = toml::parse(toml_text, source_name);
  if (!parsed) {
    const toml::parse_error& err = parsed.error();
    return fail(errc::parse, std::string(err.description()), place(source_name, err.source()));
  }
  return parse_root(source_name, parsed.table());
#endif
}

result<map> load_map(std::string_view name_or_path) {
  namespace fs = std::filesystem;
  fs::path path(name_or_path);
  std::error_code ec;
  const bool plain_name = name_or_path.find('/') == std::string_view::npos &&
                          path.extension() != ".toml";
  if (plain_name) {
    const fs::path builtin = data_dir() / "maps" / (std::string(name_or_path) + ".toml");
    if (fs::exists(builtin, ec)) {
      path = builtin;
    } else if (!fs::exists(path, ec)) {
      std::string known;
      for (const std::string& b : builtin_maps()) known += (known.empty() ? "" : ", ") + b;
      return fail(errc::not_found,
                  "no built-in map '" + std::string(name_or_path) + "' (built-in: " + known + ")",
                  std::string(name_or_path));
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(errc::io, "cannot read the map file", path.string());
  std::ostringstream text;
  text << in.rdbuf();
  COTTL_ASSIGN_OR_RETURN(map m, parse_map(text.str(), path.string()));
  if (m.name.empty()) m.name = path.stem().string();
  m.source = path;
  return m;
}

std::vector<std::string> builtin_maps() {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(data_dir() / "maps", ec)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

map grid_map(std::uint32_t width, std::uint32_t height) {
  map m;
  m.name = "grid " + std::to_string(width) + "x" + std::to_string(height);
  m.regions.reserve(std::size_t(width) * height);
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      region r;
      r.id = "c" + std::to_string(x) + "_" + std::to_string(y);
      r.x = x;
      r.y = y;
      m.regions.push_back(std::move(r));
    }
  }
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::uint32_t i = y * width + x;
      if (x + 1 < width) m.moves.push_back({i, i + 1, 1.0, false});
      if (y + 1 < height) m.moves.push_back({i, i + width, 1.0, false});
    }
  }
  const auto ok = m.finish();
  (void)ok;
  return m;
}

void label(map& grid, std::uint32_t x, std::uint32_t y, std::string_view p) {
  const std::size_t width = grid.regions.empty() ? 0 : std::size_t(*grid.regions.back().x) + 1;
  grid.regions.at(std::size_t(y) * width + x).propositions.insert(std::string(p));
}

}  // namespace cottl::planner

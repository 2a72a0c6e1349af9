#pragma once
// A picture of a map and a plan on it, as SVG drawn by the project (no Graphviz): regions as
// labelled boxes coloured after their rooms, floors as bands, moves as lines (arrows when one-way,
// costs when not 1), the plan's steps numbered in blue and its loop in orange.

#include <filesystem>
#include <string>
#include <string_view>

#include "cottl/base/error.hpp"
#include "cottl/planner/map.hpp"
#include "cottl/planner/plan.hpp"

namespace cottl::planner {

struct svg_options {
  std::string title;    ///< a line at the top (e.g. the formula); "" = the map's name
  double cell_x = 180;  ///< pixels per unit of region x
  double cell_y = 120;  ///< pixels per unit of region y
};

/// The SVG document. Regions without `x`/`y` are laid out in breadth-first layers from the start.
/// `p` may be null (the map alone) or a plan without `exists` (the map and the reason).
[[nodiscard]] std::string render_svg(const map& m, const lasso_plan* p,
                                     const svg_options& options = {});

/// Writes `content` to `path` atomically: a temporary file in the same folder, then a rename,
/// so a reader never sees half a picture. Errors: errc::io naming the path.
[[nodiscard]] result<void> write_file_atomic(const std::filesystem::path& path,
                                             std::string_view content);

}  // namespace cottl::planner

#pragma once
// Where cottl finds the data it ships (domains, prompts, maps).

#include <filesystem>

namespace cottl {

/// The shipped data folder: $COTTL_DATA if set, else the folder next to the executable
/// (../share/cottl), else the source tree's data/ folder this build was configured with.
[[nodiscard]] std::filesystem::path data_dir();

}  // namespace cottl

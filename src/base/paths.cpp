#include "cottl/base/paths.hpp"

#include <cstdlib>
#include <system_error>

namespace cottl {

std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("COTTL_DATA"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = self.parent_path().parent_path() / "share" / "cottl";
    if (fs::is_directory(installed / "domains", ec)) return installed;
  }
  return COTTL_DATA_DIR;
}

}  // namespace cottl

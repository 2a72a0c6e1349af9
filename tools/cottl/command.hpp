#pragma once
// The subcommand registry: each cmd_<name>.cpp registers itself with COTTL_COMMAND, and
// main.cpp only dispatches. A command returns the process exit status:
// 0 yes/ok, 1 a negative answer (not equivalent, no plan), 2 an error.

#include <string_view>
#include <vector>

namespace cottl::cli {

struct command {
  std::string_view name;
  std::string_view summary;  ///< one line for `cottl --help`
  int (*run)(int argc, char** argv);  ///< argv[0] is "cottl <name>"
};

/// Every registered command, sorted by name.
[[nodiscard]] const std::vector<command>& commands();

struct registrar {
  explicit registrar(command c);
};

inline constexpr int exit_ok = 0;
inline constexpr int exit_negative = 1;
inline constexpr int exit_error = 2;

}  // namespace cottl::cli

/// Registers `fn` as `cottl NAME`; use once at namespace scope in cmd_<name>.cpp.
#define COTTL_COMMAND(name, summary, fn) \
  static const ::cottl::cli::registrar cottl_registrar_##fn{::cottl::cli::command{name, summary, fn}}

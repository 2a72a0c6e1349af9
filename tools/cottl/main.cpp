// cottl: natural-language planning instructions to LTL. This file only dispatches to the
// subcommands registered by the cmd_<name>.cpp files.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "command.hpp"

namespace cottl::cli {

namespace {
std::vector<command>& registry() {
  static std::vector<command> r;
  return r;
}

void usage(std::FILE* out) {
  std::fprintf(out,
               "cottl %s: natural-language planning instructions to Linear Temporal Logic\n\n"
               "usage: cottl <command> [options]   (cottl <command> --help for its options)\n\n"
               "commands:\n",
               COTTL_VERSION);
  for (const command& c : commands()) {
    std::fprintf(out, "  %-11.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  }
  std::fprintf(out,
               "\nexit status: 0 ok / yes, 1 a negative answer (not equivalent, no plan), "
               "2 an error\n");
}
}  // namespace

registrar::registrar(command c) {
  auto& r = registry();
  r.insert(std::upper_bound(r.begin(), r.end(), c,
                            [](const command& a, const command& b) { return a.name < b.name; }),
           c);
}

const std::vector<command>& commands() { return registry(); }

}  // namespace cottl::cli

int main(int argc, char** argv) {
  using namespace cottl::cli;
  if (argc < 2) {
    usage(stderr);
    return exit_error;
  }
  const std::string_view sub = argv[1];
  if (sub == "--help" || sub == "-h" || sub == "help") {
    usage(stdout);
    return exit_ok;
  }
  if (sub == "--version" || sub == "version") {
    std::printf("cottl %s\n", COTTL_VERSION);
    return exit_ok;
  }
  const auto& cmds = commands();
  const auto it = std::find_if(cmds.begin(), cmds.end(),
                               [&](const command& c) { return c.name == sub; });
  if (it == cmds.end()) {
    std::fprintf(stderr, "cottl: unknown command '%s' (see cottl --help)\n", argv[1]);
    return exit_error;
  }
  std::string name = "cottl " + std::string(sub);
  argv[1] = name.data();
  try {
    return it->run(argc - 1, argv + 1);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cottl %s: error: %s\n", argv[1] + 6, e.what());
  } catch (...) {
    std::fprintf(stderr, "cottl: error: unexpected failure\n");
  }
  return exit_error;
}

#include "cottl/base/error.hpp"

namespace cottl {

const char* to_string(errc code) noexcept {
  switch (code) {
    case errc::invalid_input: return "invalid_input";
    case errc::parse: return "parse";
    case errc::io: return "io";
    case errc::not_found: return "not_found";
    case errc::limit_exceeded: return "limit_exceeded";
    case errc::timeout: return "timeout";
    case errc::network: return "network";
    case errc::model: return "model";
    case errc::unsupported: return "unsupported";
    case errc::internal: return "internal";
  }
  return "internal";
}

std::string error::what() const {
  if (where.empty()) return message;
  return where + ": " + message;
}

}  // namespace cottl

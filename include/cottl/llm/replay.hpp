#pragma once
// Recording and replaying exchanges with a language model, so that a paid run can be reproduced
// offline bit for bit. A recording is JSONL, one exchange a line:
//   {"hash": "<request_hash>", "request": <request body>, "response": {"choices": [...], "usage": {...}}}

#include <filesystem>
#include <memory>

#include "cottl/base/error.hpp"
#include "cottl/llm/backend.hpp"

namespace cottl::llm {

/// A backend that answers from a recording. Identical requests recorded several times are
/// answered in the recorded order; a request not in the file (or asked more often than
/// recorded) is an errc::not_found error naming its hash. Errors when loading name file:line.
[[nodiscard]] result<std::unique_ptr<backend>> make_replay_backend(const std::filesystem::path& file);

/// Wraps `inner` so that every successful exchange is written to `file`. Lines go to
/// `file.partial` as they happen; the destructor (or `finish_recording`) renames it onto `file`,
/// so `file` itself is never partial. Failed exchanges are not recorded. Errors: the partial
/// file cannot be created (errc::io).
[[nodiscard]] result<std::unique_ptr<backend>> make_recording_backend(
    std::unique_ptr<backend> inner, const std::filesystem::path& file);

/// Flushes and renames a recording made by make_recording_backend onto its file now (the
/// destructor does it otherwise). Does nothing for other backends.
[[nodiscard]] result<void> finish_recording(backend& b);

}  // namespace cottl::llm

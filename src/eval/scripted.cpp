#include "cottl/eval/scripted.hpp"

#include <fstream>
#include <thread>

#include "cottl/base/text.hpp"

namespace cottl::eval {

scripted_translator::scripted_translator(std::map<std::string, std::string, std::less<>> answers,
                                         ltl::parse_options syntax,
                                         std::chrono::milliseconds delay)
    : answers_(std::move(answers)), syntax_(std::move(syntax)), delay_(delay) {}

scripted_translator::scripted_translator(scripted_translator&& other) noexcept
    : answers_(std::move(other.answers_)), syntax_(std::move(other.syntax_)),
      delay_(other.delay_), calls_(other.calls_.load()) {}

result<scripted_translator> scripted_translator::from_file(const std::filesystem::path& path,
                                                           ltl::parse_options syntax,
                                                           std::chrono::milliseconds delay) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(errc::io, "cannot open script", path.string());
  std::map<std::string, std::string, std::less<>> answers;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::size_t at = line.rfind(';');
    if (at == std::string::npos) {
      return fail(errc::invalid_input, "expected 'instruction;answer'",
                  path.string() + ":" + std::to_string(number));
    }
    answers[std::string(trim(std::string_view(line).substr(0, at)))] =
        std::string(trim(std::string_view(line).substr(at + 1)));
  }
  return scripted_translator(std::move(answers), std::move(syntax), delay);
}

nlp::translation scripted_translator::translate(std::string_view instruction) const {
  ++calls_;
  if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
  nlp::translation t;
  const auto it = answers_.find(trim(instruction));
  if (it == answers_.end()) {
    t.failure = error{errc::not_found, "no scripted answer", std::string(instruction)};
    return t;
  }
  if (!it->second.empty() && it->second.front() == '!') {
    t.failure = error{errc::model, it->second.substr(1), {}};
    return t;
  }
  ltl::parse_result parsed = ltl::parse(it->second, syntax_);
  if (!parsed) {
    t.failure = error{errc::model, "scripted answer does not parse", it->second};
    return t;
  }
  t.value = parsed.value;
  t.text = it->second;
  t.confidence = 1.0;
  t.reasoning = "scripted";
  t.tokens.requests = 1;
  return t;
}

}  // namespace cottl::eval

#pragma once
// Tokenisation and grounding: finding each proposition's mentions in an instruction.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/nlp/domain.hpp"

namespace cottl::nlp {

struct token {
  std::string text;   ///< as written
  std::string norm;   ///< lower-cased, contractions and number words normalised ("n't" -> "not", "one" -> "1")
  std::string lemma;  ///< base form ("rooms" -> "room", "going" -> "go")
  std::size_t begin = 0;  ///< byte offset in the instruction
  std::size_t end = 0;
  bool punct = false;     ///< punctuation ("," "." "/" ...), never part of a mention
};

/// Splits an instruction into tokens; copes with "do n't", stray punctuation, capitals, UTF-8.
/// Linear in the input; never fails (invalid UTF-8 bytes are kept inside words).
[[nodiscard]] std::vector<token> tokenize(std::string_view instruction);

/// The base form of one lower-cased word, by rule ("rooms" -> "room", "went" -> "go").
[[nodiscard]] std::string lemmatize(std::string_view norm);

/// One mention of a proposition: tokens [first, last) of the tokenised instruction.
struct mention {
  std::string proposition;
  std::size_t first = 0;
  std::size_t last = 0;
  std::string text;    ///< the words as written
  double score = 1.0;  ///< 1 for an exact match, lower for a typo-tolerant one
  std::string phrase;  ///< the domain phrase that matched ("blue room"; "blue" for a lone word)
};

/// Words that look like a mention but match several propositions, or none.
struct ambiguity {
  std::size_t first = 0;
  std::size_t last = 0;
  std::string text;
  std::vector<std::string> candidates;  ///< empty: unknown
};

struct grounding {
  std::vector<token> tokens;
  std::vector<mention> mentions;  ///< in token order, non-overlapping
  std::vector<ambiguity> ambiguous;
  std::vector<ambiguity> unknown;
  /// Propositions the domain implies without a mention (`implied = "always"|"otherwise"`).
  std::vector<std::string> implied;

  /// The distinct propositions mentioned, in order of first mention, then the implied ones.
  [[nodiscard]] std::vector<std::string> propositions() const;
  /// The distinct propositions mentioned, without the implied ones.
  [[nodiscard]] std::vector<std::string> mentioned() const;
};

/// Grounds instructions against one domain. Building it compiles the domain's lexicon;
/// `ground` is const and thread-safe.
class grounder {
 public:
  explicit grounder(const domain& d);
  ~grounder();
  grounder(grounder&&) noexcept;
  grounder& operator=(grounder&&) noexcept;

  [[nodiscard]] grounding ground(std::string_view instruction) const;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace cottl::nlp

#pragma once
// The LTL formula type: immutable and hash-consed, so that `==` is a pointer compare.
// Every module speaks it; construction applies only cheap, semantics-preserving rewrites.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cottl::ltl {

/// The operators. `conj` and `disj` are n-ary; `iff`, `exclusive_or` and the temporal binary
/// operators keep their operand order.
enum class op : std::uint8_t {
  ff,              ///< false
  tt,              ///< true
  ap,              ///< an atomic proposition
  neg,             ///< !a
  next,            ///< X a
  eventually,      ///< F a
  always,          ///< G a
  conj,            ///< a & b & ...
  disj,            ///< a | b | ...
  implies,         ///< a -> b
  iff,             ///< a <-> b
  exclusive_or,    ///< a xor b
  until,           ///< a U b (strong)
  release,         ///< a R b (weak)
  weak_until,      ///< a W b
  strong_release,  ///< a M b
};

/// A short name for an operator, for messages and JSON ("until", "conj", ...).
[[nodiscard]] const char* to_string(op kind) noexcept;

namespace detail {
struct node;
}

/// A handle to a hash-consed formula node. Copying is free; nodes live for the whole program
/// (a process-wide unique table, safe to use from several threads).
///
/// Construction rewrites (and nothing else): constants are folded (`a & false` = false,
/// `F true` = true, `true U a` = `F a`, ...), `!!a` = a, `F F a` = `F a`, `G G a` = `G a`,
/// `X` of a constant is the constant, n-ary `&`/`|` are flattened, de-duplicated, contain no
/// complementary literals (`a & !a` = false), and are sorted in a canonical structural order,
/// so `b & a` and `a & b` are one node.
class formula {
 public:
  /// The null formula: no node. Only `valid()`, `==` and hashing may be used on it.
  formula() noexcept = default;

  [[nodiscard]] static formula tt();
  [[nodiscard]] static formula ff();
  /// An atomic proposition; any non-empty name (spaces and quotes included).
  [[nodiscard]] static formula ap(std::string_view name);
  [[nodiscard]] static formula neg(formula f);
  [[nodiscard]] static formula next(formula f);
  [[nodiscard]] static formula eventually(formula f);
  [[nodiscard]] static formula always(formula f);
  [[nodiscard]] static formula conj(std::vector<formula> operands);
  [[nodiscard]] static formula conj(formula a, formula b);
  [[nodiscard]] static formula disj(std::vector<formula> operands);
  [[nodiscard]] static formula disj(formula a, formula b);
  [[nodiscard]] static formula implies(formula a, formula b);
  [[nodiscard]] static formula iff(formula a, formula b);
  [[nodiscard]] static formula exclusive_or(formula a, formula b);
  [[nodiscard]] static formula until(formula a, formula b);
  [[nodiscard]] static formula release(formula a, formula b);
  [[nodiscard]] static formula weak_until(formula a, formula b);
  [[nodiscard]] static formula strong_release(formula a, formula b);

  /// Generic builders, by operator. Preconditions: the operator takes that many operands
  /// (`unary`: neg/next/eventually/always; `binary`: any two-operand operator, conj and disj
  /// included; `nary`: conj or disj).
  [[nodiscard]] static formula unary(op kind, formula f);
  [[nodiscard]] static formula binary(op kind, formula a, formula b);
  [[nodiscard]] static formula nary(op kind, std::vector<formula> operands);

  [[nodiscard]] bool valid() const noexcept { return node_ != nullptr; }
  explicit operator bool() const noexcept { return valid(); }

  [[nodiscard]] op kind() const noexcept;
  [[nodiscard]] bool is(op k) const noexcept { return valid() && kind() == k; }
  [[nodiscard]] bool is_constant() const noexcept { return is(op::tt) || is(op::ff); }
  /// An atomic proposition or its negation.
  [[nodiscard]] bool is_literal() const noexcept;
  /// No temporal operator anywhere inside.
  [[nodiscard]] bool is_boolean() const noexcept;

  /// Number of operands (0 for constants and propositions).
  [[nodiscard]] std::size_t arity() const noexcept;
  [[nodiscard]] formula operator[](std::size_t i) const noexcept;
  [[nodiscard]] std::span<const formula> operands() const noexcept;
  /// The proposition's name. Precondition: `is(op::ap)`.
  [[nodiscard]] const std::string& name() const noexcept;

  /// Number of nodes of the syntax tree (shared subformulas counted each time they occur).
  [[nodiscard]] std::size_t length() const noexcept;
  /// Height of the syntax tree (1 for a proposition or constant).
  [[nodiscard]] std::size_t depth() const noexcept;
  /// Unique creation number of the node: stable within a process, not across processes.
  [[nodiscard]] std::uint32_t id() const noexcept;
  [[nodiscard]] std::size_t hash() const noexcept;

  friend bool operator==(formula a, formula b) noexcept { return a.node_ == b.node_; }

  /// The canonical structural order used for `&`/`|` operands: deterministic across runs
  /// (it depends on structure and names only). Constants first, then literals by name
  /// (`a` before `!a`), then other operators by kind and operands.
  [[nodiscard]] static std::strong_ordering compare(formula a, formula b) noexcept;

 private:
  explicit formula(const detail::node* n) noexcept : node_(n) {}
  friend struct detail::node;
  friend class builder_access;
  const detail::node* node_ = nullptr;
};

/// A strict weak order for ordered containers: the canonical structural order.
struct structural_less {
  bool operator()(formula a, formula b) const noexcept { return formula::compare(a, b) < 0; }
};

}  // namespace cottl::ltl

template <>
struct std::hash<cottl::ltl::formula> {
  std::size_t operator()(cottl::ltl::formula f) const noexcept { return f.hash(); }
};

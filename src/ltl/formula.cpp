#include "cottl/ltl/formula.hpp"

#include <algorithm>
#include <deque>
#include <mutex>
#include <unordered_set>

#include "cottl/base/assert.hpp"

namespace cottl::ltl {

namespace detail {

struct node {
  op kind;
  bool boolean;
  std::uint32_t id;
  std::size_t hash;
  std::size_t length;
  std::size_t depth;
  std::string name;
  std::vector<formula> operands;

  static const node* get(formula f) noexcept { return f.node_; }
  static formula wrap(const node* n) noexcept { return formula(n); }
};

}  // namespace detail

namespace {

using detail::node;

std::size_t mix(std::size_t h, std::size_t v) noexcept {
  return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
}

std::size_t node_hash(op kind, std::string_view name, std::span<const formula> operands) {
  std::size_t h = std::hash<std::string_view>{}(name);
  h = mix(h, static_cast<std::size_t>(kind));
  for (const formula f : operands) h = mix(h, f.id());
  return h;
}

// Lookup key: a transparent view of a node under construction.
struct key {
  op kind;
  std::string_view name;
  std::span<const formula> operands;
  std::size_t hash;
};

struct node_hasher {
  using is_transparent = void;
  std::size_t operator()(const node* n) const noexcept { return n->hash; }
  std::size_t operator()(const key& k) const noexcept { return k.hash; }
};

struct node_equal {
  using is_transparent = void;
  static bool same(const node* n, const key& k) noexcept {
    return n->kind == k.kind && n->name == k.name &&
           std::equal(n->operands.begin(), n->operands.end(), k.operands.begin(),
                      k.operands.end());
  }
  bool operator()(const node* a, const node* b) const noexcept { return a == b; }
  bool operator()(const node* a, const key& b) const noexcept { return same(a, b); }
  bool operator()(const key& a, const node* b) const noexcept { return same(b, a); }
};

// The process-wide unique table. Nodes are never freed: formulas are small and few, and a
// handle stays valid for the life of the program.
class table {
 public:
  static table& instance() {
    static table* t = new table();  // never destroyed: handles may outlive static teardown
    return *t;
  }

  const node* intern(op kind, std::string_view name, std::vector<formula> operands) {
    const key k{kind, name, operands, node_hash(kind, name, operands)};
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = nodes_.find(k); it != nodes_.end()) return *it;
    node& n = storage_.emplace_back();
    n.kind = kind;
    n.id = static_cast<std::uint32_t>(storage_.size());
    n.hash = k.hash;
    n.name = std::string(name);
    n.boolean = kind != op::next && kind != op::eventually && kind != op::always &&
                kind != op::until && kind != op::release && kind != op::weak_until &&
                kind != op::strong_release;
    std::size_t length = 1;
    std::size_t depth = 0;
    for (const formula f : operands) {
      const node* c = node::get(f);
      length = length + c->length < length ? SIZE_MAX : length + c->length;  // saturate
      depth = std::max(depth, c->depth);
      n.boolean = n.boolean && c->boolean;
    }
    n.length = length;
    n.depth = depth + 1;
    n.operands = std::move(operands);
    nodes_.insert(&n);
    return &n;
  }

 private:
  std::mutex mutex_;
  std::deque<node> storage_;
  std::unordered_set<const node*, node_hasher, node_equal> nodes_;
};

formula make(op kind, std::vector<formula> operands = {}, std::string_view name = {}) {
  return node::wrap(table::instance().intern(kind, name, std::move(operands)));
}

int rank(formula f) noexcept {
  if (f.is_constant()) return 0;
  if (f.is_literal()) return 1;
  return 2;
}

const std::string& literal_name(formula f) noexcept {
  return f.is(op::ap) ? f.name() : f[0].name();
}

// Shared body of the n-ary `&` and `|`: `absorbing` is false for `&`, true for `|`.
formula make_nary(op kind, std::vector<formula> in) {
  const op absorbing = kind == op::conj ? op::ff : op::tt;
  const op neutral = kind == op::conj ? op::tt : op::ff;
  std::vector<formula> flat;
  flat.reserve(in.size());
  for (const formula f : in) {
    COTTL_ASSERT(f.valid(), "null formula given to a connective");
    if (f.is(absorbing)) return make(absorbing);
    if (f.is(neutral)) continue;
    if (f.is(kind)) {
      flat.insert(flat.end(), f.operands().begin(), f.operands().end());
    } else {
      flat.push_back(f);
    }
  }
  std::sort(flat.begin(), flat.end(), structural_less{});
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  // A formula together with its negation: `a & !a` is false, `a | !a` is true.
  for (const formula f : flat) {
    if (f.is(op::neg) &&
        std::binary_search(flat.begin(), flat.end(), f[0], structural_less{})) {
      return make(absorbing);
    }
  }
  if (flat.empty()) return make(neutral);
  if (flat.size() == 1) return flat.front();
  return make(kind, std::move(flat));
}

}  // namespace

const char* to_string(op kind) noexcept {
  switch (kind) {
    case op::ff: return "false";
    case op::tt: return "true";
    case op::ap: return "ap";
    case op::neg: return "not";
    case op::next: return "next";
    case op::eventually: return "eventually";
    case op::always: return "always";
    case op::conj: return "and";
    case op::disj: return "or";
    case op::implies: return "implies";
    case op::iff: return "iff";
    case op::exclusive_or: return "xor";
    case op::until: return "until";
    case op::release: return "release";
    case op::weak_until: return "weak_until";
    case op::strong_release: return "strong_release";
  }
  return "?";
}

formula formula::tt() {
  static const formula f = make(op::tt);
  return f;
}

formula formula::ff() {
  static const formula f = make(op::ff);
  return f;
}

formula formula::ap(std::string_view name) {
  COTTL_ASSERT(!name.empty(), "an atomic proposition needs a name");
  return make(op::ap, {}, name);
}

formula formula::neg(formula f) {
  COTTL_ASSERT(f.valid(), "null formula");
  if (f.is(op::tt)) return ff();
  if (f.is(op::ff)) return tt();
  if (f.is(op::neg)) return f[0];
  return make(op::neg, {f});
}

formula formula::next(formula f) {
  COTTL_ASSERT(f.valid(), "null formula");
  if (f.is_constant()) return f;
  return make(op::next, {f});
}

formula formula::eventually(formula f) {
  COTTL_ASSERT(f.valid(), "null formula");
  if (f.is_constant() || f.is(op::eventually)) return f;
  return make(op::eventually, {f});
}

formula formula::always(formula f) {
  COTTL_ASSERT(f.valid(), "null formula");
  if (f.is_constant() || f.is(op::always)) return f;
  return make(op::always, {f});
}

formula formula::conj(std::vector<formula> operands) { return make_nary(op::conj, std::move(operands)); }
formula formula::conj(formula a, formula b) { return make_nary(op::conj, {a, b}); }
formula formula::disj(std::vector<formula> operands) { return make_nary(op::disj, std::move(operands)); }
formula formula::disj(formula a, formula b) { return make_nary(op::disj, {a, b}); }

formula formula::implies(formula a, formula b) {
  COTTL_ASSERT(a.valid() && b.valid(), "null formula");
  if (a.is(op::tt)) return b;
  if (a.is(op::ff) || b.is(op::tt) || a == b) return tt();
  if (b.is(op::ff)) return neg(a);
  return make(op::implies, {a, b});
}

formula formula::iff(formula a, formula b) {
  COTTL_ASSERT(a.valid() && b.valid(), "null formula");
  if (a == b) return tt();
  if (a.is(op::tt)) return b;
  if (b.is(op::tt)) return a;
  if (a.is(op::ff)) return neg(b);
  if (b.is(op::ff)) return neg(a);
  return make(op::iff, {a, b});
}

formula formula::exclusive_or(formula a, formula b) {
  COTTL_ASSERT(a.valid() && b.valid(), "null formula");
  if (a == b) return ff();
  if (a.is(op::ff)) return b;
  if (b.is(op::ff)) return a;
  if (a.is(op::tt)) return neg(b);
  if (b.is(op::tt)) return neg(a);
  return make(op::exclusive_or, {a, b});
}

formula formula::until(formula a, formula b) {
  COTTL_ASSERT(a.valid() && b.valid(), "null formula");
  if (b.is_constant() || a.is(op::ff) || a == b) return b;
  if (a.is(op::tt)) return eventually(b);
  return make(op::until, {a, b});
}

formula formula::release(formula a, formula b) {
  COTTL_ASSERT(a.valid() && b.valid(), "null formula");
  if (b.is_constant() || a.is(op::tt) || a == b) return b;
  if (a.is(op::ff)) return always(b);
  return make(op::release, {a, b});
}

formula formula::weak_until(formula a, formula b) {
  COTTL_ASSERT(a.valid() && b.valid(), "null formula");
  if (b.is(op::tt) || a.is(op::tt)) return tt();
  if (a.is(op::ff) || a == b) return b;
  if (b.is(op::ff)) return always(a);
  return make(op::weak_until, {a, b});
}

formula formula::strong_release(formula a, formula b) {
  COTTL_ASSERT(a.valid() && b.valid(), "null formula");
  // a M b is b U (a & b).
  if (b.is(op::ff) || a.is(op::ff)) return ff();
  if (a.is(op::tt) || a == b) return b;
  if (b.is(op::tt)) return eventually(a);
  return make(op::strong_release, {a, b});
}

formula formula::unary(op kind, formula f) {
  switch (kind) {
    case op::neg: return neg(f);
    case op::next: return next(f);
    case op::eventually: return eventually(f);
    case op::always: return always(f);
    default: break;
  }
  COTTL_ASSERT(false, "unary() needs a unary operator");
  return {};
}

formula formula::binary(op kind, formula a, formula b) {
  switch (kind) {
    case op::conj: return conj(a, b);
    case op::disj: return disj(a, b);
    case op::implies: return implies(a, b);
    case op::iff: return iff(a, b);
    case op::exclusive_or: return exclusive_or(a, b);
    case op::until: return until(a, b);
    case op::release: return release(a, b);
    case op::weak_until: return weak_until(a, b);
    case op::strong_release: return strong_release(a, b);
    default: break;
  }
  COTTL_ASSERT(false, "binary() needs a binary operator");
  return {};
}

formula formula::nary(op kind, std::vector<formula> operands) {
  COTTL_ASSERT(kind == op::conj || kind == op::disj, "nary() needs & or |");
  return make_nary(kind, std::move(operands));
}

op formula::kind() const noexcept { return node_->kind; }

bool formula::is_literal() const noexcept {
  return is(op::ap) || (is(op::neg) && (*this)[0].is(op::ap));
}

bool formula::is_boolean() const noexcept { return node_->boolean; }
std::size_t formula::arity() const noexcept { return node_->operands.size(); }

formula formula::operator[](std::size_t i) const noexcept {
  COTTL_ASSERT(i < node_->operands.size(), "operand index out of range");
  return node_->operands[i];
}

std::span<const formula> formula::operands() const noexcept { return node_->operands; }

const std::string& formula::name() const noexcept {
  COTTL_ASSERT(is(op::ap), "name() of a formula that is not a proposition");
  return node_->name;
}

std::size_t formula::length() const noexcept { return node_->length; }
std::size_t formula::depth() const noexcept { return node_->depth; }
std::uint32_t formula::id() const noexcept { return node_ ? node_->id : 0; }
std::size_t formula::hash() const noexcept { return node_ ? node_->hash : 0; }

std::strong_ordering formula::compare(formula a, formula b) noexcept {
  if (a == b) return std::strong_ordering::equal;
  const int ra = rank(a);
  const int rb = rank(b);
  if (ra != rb) return ra <=> rb;
  if (ra == 0) return a.kind() <=> b.kind();
  if (ra == 1) {
    if (const int c = literal_name(a).compare(literal_name(b)); c != 0) return c <=> 0;
    return a.is(op::neg) <=> b.is(op::neg);
  }
  if (a.kind() != b.kind()) return a.kind() <=> b.kind();
  if (a.arity() != b.arity()) return a.arity() <=> b.arity();
  for (std::size_t i = 0; i < a.arity(); ++i) {
    if (const auto c = compare(a[i], b[i]); c != 0) return c;
  }
  return std::strong_ordering::equal;  // unreachable for distinct hash-consed nodes
}

}  // namespace cottl::ltl

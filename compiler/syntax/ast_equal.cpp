#include "compiler/syntax/ast_equal.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace ctl {
namespace {

using ast::Csg;
using ast::Value;

bool sameNumber(double a, double b) {
  return a == b && std::signbit(a) == std::signbit(b);
}

bool sameNumbers(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!sameNumber(a[i], b[i])) return false;
  return true;
}

bool sameValue(const Value& a, const Value& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Value::Kind::Number:
    case Value::Kind::Percent:
      return sameNumber(a.number, b.number);
    case Value::Kind::Range:
    case Value::Kind::Ratio:
      return sameNumber(a.number, b.number) && sameNumber(a.second, b.second);
    case Value::Kind::Vector:
      return sameNumbers(a.items, b.items);
    case Value::Kind::String:
    case Value::Kind::Word:
      return a.text == b.text;
    case Value::Kind::Arrow:
      return true;
  }
  return false;
}

// Independent of format.cpp on purpose: a message must not hide a formatter bug.
std::string describe(const Value& v) {
  switch (v.kind) {
    case Value::Kind::Number:
      return fmt::format("{}", v.number);
    case Value::Kind::Percent:
      return fmt::format("{}%", v.number);
    case Value::Kind::Range:
      return fmt::format("{}..{}", v.number, v.second);
    case Value::Kind::Ratio:
      return fmt::format("{}:{}", v.number, v.second);
    case Value::Kind::Vector:
      return fmt::format("({})", fmt::join(v.items, ", "));
    case Value::Kind::String:
      return fmt::format("string \"{}\"", v.text);
    case Value::Kind::Word:
      return fmt::format("word '{}'", v.text);
    case Value::Kind::Arrow:
      return "->";
  }
  return "?";
}

// Fully bracketed, so that the message shows the tree.
std::string describe(const Csg* c) {
  if (!c) return "(nothing)";
  if (c->op == Csg::Op::Leaf) return c->name;
  const char* op = c->op == Csg::Op::Intersection ? "*" : c->op == Csg::Op::Union ? "+" : "-";
  return fmt::format("({} {} {})", describe(c->left.get()), op, describe(c->right.get()));
}

bool sameCsg(const Csg* a, const Csg* b) {
  if (!a || !b) return a == b;
  if (a->op != b->op) return false;
  if (a->op == Csg::Op::Leaf) return a->name == b->name;
  return sameCsg(a->left.get(), b->left.get()) && sameCsg(a->right.get(), b->right.get());
}

// Walks both trees in step; on the first difference writes where and what to *why.
class Comparer {
 public:
  explicit Comparer(std::string* why) : why_(why) {}

  bool stmts(const std::vector<ast::Stmt>& a, const std::vector<ast::Stmt>& b,
             const std::string& parent) {
    size_t n = std::min(a.size(), b.size());
    for (size_t i = 0; i < n; ++i) {
      std::string at = parent.empty() ? label(a[i], i) : parent + " > " + label(a[i], i);
      if (!stmt(a[i], b[i], at)) return false;
    }
    if (a.size() != b.size()) {
      std::string first = a.size() > n ? "extra " + label(a[n], n) + " in the first"
                                       : "extra " + label(b[n], n) + " in the second";
      return fail(parent.empty() ? "file" : parent,
                  fmt::format("{} vs {} statements ({})", a.size(), b.size(), first));
    }
    return true;
  }

 private:
  std::string* why_;

  static std::string label(const ast::Stmt& s, size_t i) {
    if (s.headRange.valid())
      return fmt::format("statement {} (line {}, '{}')", i + 1, s.headRange.line, s.head);
    return fmt::format("statement {} ('{}')", i + 1, s.head);
  }

  bool fail(const std::string& where, const std::string& what) {
    if (why_) *why_ = where.empty() ? what : where + ": " + what;
    return false;
  }

  bool stmt(const ast::Stmt& a, const ast::Stmt& b, const std::string& where) {
    if (a.head != b.head) return fail(where, fmt::format("head '{}' vs '{}'", a.head, b.head));
    if (a.binding != b.binding)
      return fail(where, fmt::format("binding '{}' vs '{}'", a.binding, b.binding));
    if (!sameCsg(a.csg.get(), b.csg.get()))
      return fail(where,
                  fmt::format("display {} vs {}", describe(a.csg.get()), describe(b.csg.get())));
    size_t n = std::min(a.values.size(), b.values.size());
    for (size_t i = 0; i < n; ++i)
      if (!sameValue(a.values[i], b.values[i]))
        return fail(where, fmt::format("value {}: {} vs {}", i + 1, describe(a.values[i]),
                                       describe(b.values[i])));
    if (a.values.size() != b.values.size())
      return fail(where, fmt::format("{} vs {} values", a.values.size(), b.values.size()));
    if (!a.block != !b.block)
      return fail(where, a.block ? "a block vs none" : "no block vs a block");
    if (a.block) return stmts(a.block->stmts, b.block->stmts, where + " > block");
    return true;
  }
};

}  // namespace

bool sameTree(const ast::File& a, const ast::File& b) {
  return Comparer(nullptr).stmts(a.stmts, b.stmts, "");
}

std::string firstDifference(const ast::File& a, const ast::File& b) {
  std::string why;
  if (Comparer(&why).stmts(a.stmts, b.stmts, "")) return "";
  return why;
}

}  // namespace ctl

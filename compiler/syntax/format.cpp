#include "compiler/syntax/format.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string_view>

namespace ctl {
namespace {

using ast::Csg;
using ast::Value;

// A number as the user spelt it; a tree built by hand may lack the spelling.
std::string number(const std::string& text, double v) {
  if (!text.empty()) return text;
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '\\':
        out += "\\\\";
        break;
      case '"':
        out += "\\\"";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string value(const Value& v) {
  switch (v.kind) {
    case Value::Kind::Number:
      return number(v.text, v.number);
    case Value::Kind::String:
      return quote(v.text);
    case Value::Kind::Vector: {
      std::string out = "(";
      for (size_t i = 0; i < v.items.size(); ++i) {
        if (i) out += ", ";
        out += number(i < v.itemTexts.size() ? v.itemTexts[i] : "", v.items[i]);
      }
      return out + ")";
    }
    case Value::Kind::Range:
      return number(v.text, v.number) + ".." + number(v.secondText, v.second);
    case Value::Kind::Ratio:
      return number(v.text, v.number) + ":" + number(v.secondText, v.second);
    case Value::Kind::Percent:
      return number(v.text, v.number) + "%";
    case Value::Kind::Arrow:
      return "->";
    case Value::Kind::Word:
      return v.text;
  }
  return v.text;
}

// Binding strength: '*' over '+' and '-'; a leaf never needs brackets.
int strength(const Csg& c) {
  switch (c.op) {
    case Csg::Op::Leaf:
      return 3;
    case Csg::Op::Intersection:
      return 2;
    case Csg::Op::Union:
    case Csg::Op::Difference:
      return 1;
  }
  return 3;
}

void csg(std::string& out, const Csg* c);

// An operand of an operator of strength `outer`. Operators associate to the left,
// so a right operand of the same strength needs brackets to keep the tree.
void operand(std::string& out, const Csg* c, int outer, bool right) {
  if (!c) return;
  int s = strength(*c);
  bool brackets = c->parenthesized || s < outer || (right && s == outer);
  if (brackets) out += '(';
  csg(out, c);
  if (brackets) out += ')';
}

// The expression without its own brackets (the caller decides those).
void csg(std::string& out, const Csg* c) {
  if (!c) return;
  if (c->op == Csg::Op::Leaf) {
    out += c->name;
    return;
  }
  const char* op = c->op == Csg::Op::Intersection ? " * " : c->op == Csg::Op::Union ? " + " : " - ";
  operand(out, c->left.get(), strength(*c), false);
  out += op;
  operand(out, c->right.get(), strength(*c), true);
}

bool digits(std::string_view t) {
  return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// `frames A -B` or `frame A -B` (how `frames A-B` lexes: frame numbers are never
// negative, so it can only mean the range A..B, the canonical form): "A..B" for the
// two values from values[i], when they follow the word `frames` or `frame` (the head
// or values[i - 1]) and no number follows them.
std::optional<std::string> dashRange(const ast::Stmt& s, size_t i) {
  const auto& values = s.values;
  const bool afterFrames = i == 0 ? (s.head == "frames" || s.head == "frame") && s.binding.empty()
                                  : values[i - 1].isWord("frames") || values[i - 1].isWord("frame");
  if (!afterFrames || i + 1 >= values.size()) return std::nullopt;
  const Value& a = values[i];
  const Value& b = values[i + 1];
  if (a.kind != Value::Kind::Number || b.kind != Value::Kind::Number) return std::nullopt;
  if (!digits(a.text) || b.text.size() < 2 || b.text[0] != '-' ||
      !digits(std::string_view(b.text).substr(1)))
    return std::nullopt;
  if (i + 2 < values.size() && values[i + 2].kind == Value::Kind::Number) return std::nullopt;
  return a.text + ".." + b.text.substr(1);
}

// The statement on one line, without its block and comments.
std::string stmtText(const ast::Stmt& s) {
  std::string out = s.head;
  auto word = [&out](const std::string& w) {
    if (w.empty()) return;
    if (!out.empty()) out += ' ';
    out += w;
  };
  if (s.csg) {
    std::string e;
    operand(e, s.csg.get(), 0, false);
    word(e);
  }
  if (!s.binding.empty()) {
    word(s.binding);
    word("=");
  }
  for (size_t i = 0; i < s.values.size(); ++i) {
    const Value& v = s.values[i];
    if (const auto range = dashRange(s, i)) {
      // `frames 1-20` (frame 1, then the number -20) is written as the range it means.
      word(*range);
      ++i;
      continue;
    }
    if (i > 0 && v.isWord("deg") && s.values[i - 1].kind == Value::Kind::Number)
      out += v.text;  // `30deg`: lexes back as the number and the word
    else
      word(value(v));
  }
  return out;
}

bool emptyBlock(const ast::Block& b) {
  return b.stmts.empty() && b.openComment.empty() && b.closingComments.empty();
}

// A block kept on one line: written so, and nothing in it needs a line of its own.
bool staysInline(const ast::Block& b) {
  if (!b.inlineLayout || !b.openComment.empty() || !b.closingComments.empty()) return false;
  for (const auto& s : b.stmts)
    if (s.block || !s.leadingComments.empty() || !s.trailingComment.empty()) return false;
  return true;
}

std::string rtrim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
  return s;
}

class Printer {
 public:
  std::string out;

  void stmts(const std::vector<ast::Stmt>& list, int depth) {
    for (const auto& s : list) stmt(s, depth);
  }

  // Comment lines; "" is a blank line, written only between two other lines.
  void comments(const std::vector<std::string>& list, int depth) {
    for (const auto& c : list) {
      if (c.empty())
        blank_ = true;
      else
        line(depth, c);
    }
  }

 private:
  bool blank_ = false;   // a blank line is due before the next line
  bool atStart_ = true;  // nothing written yet in this block or file

  void line(int depth, const std::string& text) {
    if (blank_ && !atStart_) out += '\n';
    blank_ = atStart_ = false;
    out.append(2 * size_t(depth), ' ');
    out += rtrim(text);
    out += '\n';
  }

  void stmt(const ast::Stmt& s, int depth) {
    comments(s.leadingComments, depth);
    std::string text = stmtText(s);
    if (const ast::Block* b = s.block.get()) {
      if (emptyBlock(*b)) {
        text += " {}";
      } else if (staysInline(*b)) {
        text += " { ";
        for (size_t i = 0; i < b->stmts.size(); ++i) {
          if (i) text += "; ";
          text += stmtText(b->stmts[i]);
        }
        text += " }";
      } else {
        text += " {";
        if (!b->openComment.empty()) text += " " + b->openComment;
        line(depth, text);
        atStart_ = true;
        stmts(b->stmts, depth + 1);
        comments(b->closingComments, depth + 1);
        blank_ = false;  // none before '}'
        text.clear();    // (not `text = "}"`: GCC 12 warns -Wrestrict on it)
        text += '}';
      }
    }
    if (!s.trailingComment.empty()) text += " " + s.trailingComment;
    line(depth, text);
  }
};

}  // namespace

std::string format(const ast::File& file) {
  Printer p;
  p.stmts(file.stmts, 0);
  p.comments(file.trailingComments, 0);
  return p.out;
}

}  // namespace ctl

// `ctl fmt`: the formatter keeps the tree (sameTree), keeps every comment and blank
// line where the parser attached it, is idempotent, and lays scripts out as
// format.h documents. Every *.ctl in the repository must already be formatted.
#include "compiler/syntax/format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>

#include "compiler/syntax/ast_equal.h"
#include "compiler/syntax/parse.h"

namespace ctl {
namespace {

namespace fs = std::filesystem;

struct Parsed {
  std::unique_ptr<SourceFile> source;  // the tree points into it
  ast::File tree;
  std::string errors;  // rendered diagnostics; empty when it parsed cleanly
};

Parsed parseText(const std::string& text, const std::string& path = "test.ctl") {
  Parsed p;
  p.source = std::make_unique<SourceFile>(path, text);
  Diagnostics diags;
  p.tree = parse(*p.source, diags);
  for (const auto& d : diags.all()) p.errors += Diagnostics::render(d) + "\n";
  return p;
}

// Every comment and blank line the parser attached, in order, with its place.
void trivia(const std::vector<ast::Stmt>& stmts, int depth, std::vector<std::string>& out) {
  std::string at = std::to_string(depth) + " ";
  for (const auto& s : stmts) {
    for (const auto& c : s.leadingComments) out.push_back(at + "leading: " + c);
    if (s.block) {
      if (!s.block->openComment.empty()) out.push_back(at + "open: " + s.block->openComment);
      trivia(s.block->stmts, depth + 1, out);
      for (const auto& c : s.block->closingComments) out.push_back(at + "closing: " + c);
    }
    if (!s.trailingComment.empty()) out.push_back(at + "trailing: " + s.trailingComment);
  }
}

std::vector<std::string> trivia(const ast::File& f) {
  std::vector<std::string> out;
  trivia(f.stmts, 0, out);
  for (const auto& c : f.trailingComments) out.push_back("file: " + c);
  return out;
}

std::string joinLines(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += "  [" + s + "]\n";
  return out;
}

// The layout rules any formatted text obeys, whatever its input.
std::string layoutProblem(const std::string& text) {
  if (text.empty()) return "";
  if (text.back() != '\n') return "does not end with a newline";
  if (text.front() == '\n') return "starts with a blank line";
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    std::string where = "line " + std::to_string(i + 1) + " '" + l + "'";
    if (l.empty()) {
      if (i + 1 == lines.size()) return "ends with a blank line";
      if (lines[i + 1].empty()) return where + ": two blank lines";
      if (i > 0 && !lines[i - 1].empty() && lines[i - 1].back() == '{')
        return where + ": blank line after '{'";
      if (lines[i + 1].find_first_not_of(' ') != std::string::npos &&
          lines[i + 1][lines[i + 1].find_first_not_of(' ')] == '}')
        return where + ": blank line before '}'";
      continue;
    }
    if (l.back() == ' ' || l.back() == '\t' || l.back() == '\r')
      return where + ": trailing whitespace";
    size_t indent = l.find_first_not_of(' ');
    if (indent % 2) return where + ": odd indentation";
    if (l[indent] == '\t') return where + ": tab in indentation";
  }
  return "";
}

// parse(src) -> format -> parse -> format: same tree, same trivia, same text.
::testing::AssertionResult formatsCleanly(const std::string& src) {
  Parsed a = parseText(src);
  if (!a.errors.empty())
    return ::testing::AssertionFailure() << "input does not parse:\n" << a.errors << src;
  std::string once = format(a.tree);
  Parsed b = parseText(once, "formatted.ctl");
  if (!b.errors.empty())
    return ::testing::AssertionFailure() << "formatted text does not parse:\n"
                                         << b.errors << "--- input\n"
                                         << src << "--- formatted\n"
                                         << once;
  if (std::string d = firstDifference(a.tree, b.tree); !d.empty())
    return ::testing::AssertionFailure() << "tree changed: " << d << "\n--- input\n"
                                         << src << "--- formatted\n"
                                         << once;
  if (!sameTree(a.tree, b.tree)) return ::testing::AssertionFailure() << "sameTree disagrees";
  if (trivia(a.tree) != trivia(b.tree))
    return ::testing::AssertionFailure() << "comments or blank lines moved\n--- input\n"
                                         << src << "--- formatted\n"
                                         << once << "--- trivia before\n"
                                         << joinLines(trivia(a.tree)) << "--- trivia after\n"
                                         << joinLines(trivia(b.tree));
  std::string twice = format(b.tree);
  if (twice != once)
    return ::testing::AssertionFailure() << "not idempotent\n--- once\n"
                                         << once << "--- twice\n"
                                         << twice;
  if (std::string p = layoutProblem(once); !p.empty())
    return ::testing::AssertionFailure() << "layout: " << p << "\n--- formatted\n" << once;
  return ::testing::AssertionSuccess();
}

std::string fmtText(const std::string& src) {
  Parsed p = parseText(src);
  EXPECT_EQ(p.errors, "") << src;
  return format(p.tree);
}

// ------------------------------------------------------------------ corpus

const char* const kCorpus[] = {
    "",
    "\n\n\n",
    "a\n",
    "cast chief = robot { mass 40 }\n",
    "path chief on floor {\n  accelerate 12 frames to 4.0\n}\n",
    // every value kind
    "v 1 -2 3.25 .5 1e3 2.5E-2 007 1.50 100000000000000000000 0.1 -0\n",
    "v (1, 2, 3) (-1.5, .25, 1e-3) (0)\n",
    "v 1..2 -1..-2 .5...5 1e3..2E4\n",
    "v 16:9 4:3 1.5:1\n",
    "v 50% -12.5% 1e2%\n",
    "v \"\" \"hi\" \"a \\\"q\\\" b\" \"tab\\there\" \"back\\\\slash\" \"nl\\n\" \"ünï\"\n",
    "v \"raw\ttab\" \"semi; {brace} // not a comment\"\n",
    "v a -> b ->\n",
    "turn 30 deg\nturn -1.5deg\nturn 3 e5\nturn 3 deg5\nturn 1..2 deg\nturn 5% deg\n",
    "let x = 1\nlet y =\nset y = (1, 2) 3 {\n  a 1\n}\nset z = {}\n",
    // nested blocks, inline and not
    "a {\n  b {\n    c {\n      d 1\n    }\n  }\n}\n",
    "a { b 1; c 2 }\nd { e { f 1 } }\ng {}\nh { }\ni {\n}\n",
    "a { b 1; c 2 } // after\nd {\n  e 1 } // after close\n",
    "a { b 1 }; c { d 2 }; e 3\n",
    "model m {\n  display a + b * c\n  display (a + b) * c scale 2\n}\n",
    // CSG precedence and parentheses
    "display a\ndisplay (a)\ndisplay ((a))\ndisplay a + b\ndisplay a - b - c\ndisplay a - (b - "
    "c)\n",
    "display a * b + c\ndisplay a * (b + c)\ndisplay (a * b) + c\ndisplay a + b * c - d\n",
    "display head2 * (head - head5) - head3\ndisplay ((a + b) - (c * (d - e))) * f\n",
    "display a*b*c\ndisplay a * (b * c)\ndisplay a+(b+c)\ndisplay (a+b)+c\n",
    "display a + b color red 0.5\ndisplay (a) b -1 (1, 2)\n",
    // comments in every position
    "// header\n\n// about a\na 1\n",
    "a 1 // trailing\nb 2; // after separator\nc 3;d 4 // on d\n",
    "a { // after open\n  b 1\n}\n",
    "a {\n  b 1\n  // before close\n}\n",
    "a {\n  // only a comment\n}\n",
    "a { // open\n  // close\n}\n",
    "a 1\n// at end\n",
    "a 1\n\n// at end after a blank\n\n// and another\n",
    "// only\n// comments\n\n// here\n",
    "a {\n  b 1\n\n  // before close after a blank\n}\n",
    "a {\n\n  // first, after a blank\n\n  b 1\n\n\n  c 2\n\n}\n",
    "a {\n  b {\n    c 1 // deep\n  } // b\n} // a\n",
    "//\n//x\n//  spaced\n// trailing spaces   \na 1 //\n",
    // blank lines
    "a 1\n\nb 2\n\n\n\nc 3\n",
    "\n\n\na 1\n\n\n",
    "a 1\n;\nb 2\n",
    "a {\n\n\n  b 1\n\n\n  c 2\n\n\n}\n",
};

class FormatCorpus : public ::testing::TestWithParam<size_t> {};

TEST_P(FormatCorpus, KeepsTreeAndIsIdempotent) {
  EXPECT_TRUE(formatsCleanly(kCorpus[GetParam()]));
}

INSTANTIATE_TEST_SUITE_P(Scripts, FormatCorpus, ::testing::Range<size_t>(0, std::size(kCorpus)));

// ------------------------------------------------------------------ exact outputs

void expectFormat(const std::string& in, const std::string& want) {
  EXPECT_EQ(fmtText(in), want) << "input:\n" << in;
  EXPECT_TRUE(formatsCleanly(in));
  EXPECT_EQ(fmtText(want), want) << "the expected text is not canonical";
}

TEST(FormatExact, OddSpacing) {
  expectFormat("cast   chief=robot{mass    40}", "cast chief = robot { mass 40 }\n");
  expectFormat("  v ( 1 ,2,   3 )  1 .. 2   16 : 9  50 %  - 5  a->b\n",
               "v (1, 2, 3) 1..2 16:9 50% -5 a -> b\n");
  expectFormat("display   ((a+b))*c   scale 2", "display (a + b) * c scale 2\n");
}

// The one rewrite that changes the tree: `frames A-B` lexes as A and the number -B (a
// frame is never negative), and is written as the range it means.
TEST(FormatExact, DashRangeOfFramesBecomesTheRange) {
  EXPECT_EQ(fmtText("tilt 0deg -> 10deg frames 1-20\n"), "tilt 0deg -> 10deg frames 1..20\n");
  EXPECT_EQ(fmtText("render { frames 5 -7 }\n"), "render { frames 5..7 }\n");
  EXPECT_EQ(fmtText("frame 3-4\n"), "frame 3..4\n");
  // Not a frame range: left as written.
  EXPECT_EQ(fmtText("x 1-20\n"), "x 1 -20\n");
  EXPECT_EQ(fmtText("x frames 1-20 3\n"), "x frames 1 -20 3\n");
  EXPECT_EQ(fmtText("x frames 1.5-2\n"), "x frames 1.5 -2\n");
  EXPECT_TRUE(formatsCleanly(fmtText("x frames 1-20\n")));
}

TEST(FormatExact, Semicolons) {
  expectFormat("a 1; b 2;c 3;;\n;d 4", "a 1\nb 2\nc 3\nd 4\n");
  expectFormat("a {\n  b 1; c 2 }; d 3", "a {\n  b 1\n  c 2\n}\nd 3\n");
  expectFormat("a { ; b 1 ;; c 2 ; }", "a { b 1; c 2 }\n");
}

TEST(FormatExact, Tabs) {
  expectFormat("\tpath chief on floor {\n\t\taccelerate\t12 frames to 4.0\t// fast\n\t}\n",
               "path chief on floor {\n  accelerate 12 frames to 4.0 // fast\n}\n");
  expectFormat("s \"a\tb\"\t//\tkept\t\n", "s \"a\\tb\" //\tkept\n");
}

TEST(FormatExact, BlankLines) {
  expectFormat("\n\na 1\n\n\n\nb 2\n\n\n", "a 1\n\nb 2\n");
  expectFormat("a {\n\n  b 1\n\n}\n", "a {\n  b 1\n}\n");
  expectFormat("a 1\n\n\n// end\n\n", "a 1\n\n// end\n");
  expectFormat("a {\n  b 1\n\n  // last\n\n}\n", "a {\n  b 1\n\n  // last\n}\n");
}

TEST(FormatExact, Comments) {
  expectFormat("a 1    // c   \n", "a 1 // c\n");
  expectFormat("a {   // open\n      // lead\n b 1\n        // close\n   } // after\n",
               "a { // open\n  // lead\n  b 1\n  // close\n} // after\n");
  expectFormat("a { // open\n}\n", "a { // open\n}\n");
}

TEST(FormatExact, Blocks) {
  expectFormat("a { }\nb {\n}\nc {}", "a {}\nb {}\nc {}\n");
  expectFormat("a { b { c 1 } }", "a {\n  b { c 1 }\n}\n");
  expectFormat("a { b 1\n}", "a {\n  b 1\n}\n");
  expectFormat("a {\nb 1 }", "a {\n  b 1\n}\n");
}

TEST(FormatExact, Values) {
  expectFormat("turn 30 deg; turn 30deg; turn 3 e5; turn 1..2 deg",
               "turn 30deg\nturn 30deg\nturn 3 e5\nturn 1..2 deg\n");
  expectFormat("x 1.50 1e3 .5 007 -0 1E+2", "x 1.50 1e3 .5 007 -0 1E+2\n");
  expectFormat("s \"q\\\"\" \"\\\\\" \"\\n\" \"\\t\"", "s \"q\\\"\" \"\\\\\" \"\\n\" \"\\t\"\n");
}

TEST(FormatExact, Csg) {
  expectFormat("display a*b+c", "display a * b + c\n");
  expectFormat("display a-(b-c)", "display a - (b - c)\n");
  expectFormat("display a-(b+c)", "display a - (b + c)\n");
  expectFormat("display (a-b)+c", "display (a - b) + c\n");
  expectFormat("display a*(b*c)", "display a * (b * c)\n");
}

TEST(FormatExact, EmptyFiles) {
  expectFormat("", "");
  expectFormat("\n \n\t\n", "");
  expectFormat("// just this", "// just this\n");
}

// The parser keeps a blank line before a block's closing comments and the file's
// trailing comments (it used to drop it).
TEST(FormatExact, BlankBeforeClosingComments) {
  Parsed p = parseText("a {\n  b 1\n\n  // c\n}\n\n// end\n");
  ASSERT_EQ(p.errors, "");
  EXPECT_EQ(p.tree.stmts[0].block->closingComments, (std::vector<std::string>{"", "// c"}));
  EXPECT_EQ(p.tree.trailingComments, (std::vector<std::string>{"", "// end"}));
  Parsed q = parseText("a {\n\n  // c\n}\n");
  EXPECT_EQ(q.tree.stmts[0].block->closingComments, (std::vector<std::string>{"// c"}));
}

// ------------------------------------------------------------------ trees built by hand

TEST(FormatTree, CsgNeedsNoUserParentheses) {
  // a - (b - c) built without the parenthesized flag still prints its brackets.
  auto leaf = [](const char* n) {
    auto c = std::make_unique<ast::Csg>();
    c->name = n;
    return c;
  };
  auto bin = [](ast::Csg::Op op, std::unique_ptr<ast::Csg> l, std::unique_ptr<ast::Csg> r) {
    auto c = std::make_unique<ast::Csg>();
    c->op = op;
    c->left = std::move(l);
    c->right = std::move(r);
    return c;
  };
  using Op = ast::Csg::Op;
  ast::File f;
  f.stmts.emplace_back();
  f.stmts[0].head = "display";
  f.stmts[0].csg = bin(Op::Intersection, bin(Op::Union, leaf("a"), leaf("b")),
                       bin(Op::Difference, leaf("c"), bin(Op::Difference, leaf("d"), leaf("e"))));
  std::string text = format(f);
  EXPECT_EQ(text, "display (a + b) * (c - (d - e))\n");
  Parsed p = parseText(text);
  EXPECT_EQ(firstDifference(f, p.tree), "");
}

TEST(FormatTree, NumbersWithoutSpelling) {
  ast::File f;
  f.stmts.emplace_back();
  f.stmts[0].head = "v";
  ast::Value n;
  n.number = 0.1;
  f.stmts[0].values.push_back(n);
  ast::Value vec;
  vec.kind = ast::Value::Kind::Vector;
  vec.items = {1.5, -2, 1e300};
  f.stmts[0].values.push_back(vec);
  std::string text = format(f);
  EXPECT_EQ(text, "v 0.1 (1.5, -2, 1e+300)\n");
  Parsed p = parseText(text);
  EXPECT_EQ(firstDifference(f, p.tree), "");
}

// ------------------------------------------------------------------ ast_equal

TEST(AstEqual, IgnoresLayoutAndSpelling) {
  Parsed a = parseText("// c\ncast chief = robot { mass 40.0; v (1, 2) }\ndisplay ((a)) + b\n");
  Parsed b = parseText("cast chief=robot {\n  mass 40 // kg\n  v (1.0, 2e0)\n}\n\ndisplay a+b\n");
  EXPECT_TRUE(sameTree(a.tree, b.tree)) << firstDifference(a.tree, b.tree);
  EXPECT_EQ(firstDifference(a.tree, b.tree), "");
}

TEST(AstEqual, DescribesTheFirstDifference) {
  auto diff = [](const std::string& x, const std::string& y) {
    Parsed a = parseText(x), b = parseText(y);
    EXPECT_FALSE(sameTree(a.tree, b.tree)) << x << " vs " << y;
    return firstDifference(a.tree, b.tree);
  };
  EXPECT_EQ(diff("a 1\nb 2", "a 1\nc 2"), "statement 2 (line 2, 'b'): head 'b' vs 'c'");
  EXPECT_EQ(diff("p {\n  q 1 2\n}", "p {\n  q 1 3\n}"),
            "statement 1 (line 1, 'p') > block > statement 1 (line 2, 'q'): value 2: 2 vs 3");
  EXPECT_EQ(diff("cast x = r", "cast y = r"), "statement 1 (line 1, 'cast'): binding 'x' vs 'y'");
  EXPECT_EQ(diff("display a - b - c", "display a - (b - c)"),
            "statement 1 (line 1, 'display'): display ((a - b) - c) vs (a - (b - c))");
  EXPECT_EQ(diff("a 1", "a 1\nb 2"),
            "file: 1 vs 2 statements (extra statement 2 (line 2, 'b') in the second)");
  EXPECT_EQ(diff("a {}", "a"), "statement 1 (line 1, 'a'): a block vs none");
  EXPECT_EQ(diff("a 1", "a 1%"), "statement 1 (line 1, 'a'): value 1: 1 vs 1%");
  EXPECT_EQ(diff("a 0", "a -0"), "statement 1 (line 1, 'a'): value 1: 0 vs -0");
  EXPECT_EQ(diff("a \"x\"", "a x"), "statement 1 (line 1, 'a'): value 1: string \"x\" vs word 'x'");
  EXPECT_EQ(diff("a 1..2", "a 1..3"), "statement 1 (line 1, 'a'): value 1: 1..2 vs 1..3");
  EXPECT_EQ(diff("a (1, 2)", "a (1, 2, 3)"),
            "statement 1 (line 1, 'a'): value 1: (1, 2) vs (1, 2, 3)");
  EXPECT_EQ(diff("a b c", "a b"), "statement 1 (line 1, 'a'): 2 vs 1 values");
}

// ------------------------------------------------------------------ random scripts

// Random valid scripts: every value kind, random spacing, tabs, CRLF, `;`, nested
// and inline blocks, CSG with random brackets, comments and blank lines anywhere.
// Each comment is numbered, so the test can check that all survive, in order.
class ScriptGen {
 public:
  explicit ScriptGen(unsigned seed) : rng_(seed) {}

  std::string script() {
    comments.clear();
    nl_ = coin(0.15) ? "\r\n" : "\n";
    std::string out;
    body(out, 0);
    if (coin(0.2) && out.size() >= nl_.size() && out.ends_with(nl_))
      out.resize(out.size() - nl_.size());  // no final newline
    return out;
  }

  std::vector<std::string> comments;  // as the formatter must write them, in order

 private:
  std::mt19937 rng_;
  std::string nl_;
  int nextComment_ = 0;

  bool coin(double p) { return std::uniform_real_distribution<>(0, 1)(rng_) < p; }
  int pick(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(rng_); }
  template <size_t N>
  const char* oneOf(const char* const (&list)[N]) {
    return list[pick(0, int(N) - 1)];
  }

  std::string sp() { return oneOf({" ", " ", " ", "  ", "\t", " \t "}); }
  std::string optSp() { return coin(0.5) ? "" : sp(); }
  std::string indent() { return oneOf({"", "  ", "    ", "\t", " ", "      "}); }

  std::string word() {
    return oneOf({"a", "b", "chief", "robot", "floor", "deg", "e5", "E", "x_1", "_y", "to", "on"});
  }
  std::string unsignedNumber() {
    return oneOf({"0", "7", "42", "3.25", ".5", "1e3", "2.5E-2", "007", "1.50", "1E+2",
                  "100000000000000000000", "0.1"});
  }
  std::string number() {
    if (coin(0.25)) return "-" + optSp() + unsignedNumber();
    return unsignedNumber();
  }
  std::string value() {
    switch (pick(0, 8)) {
      case 0: {
        std::string n = number();
        return coin(0.3) ? n + "deg" : n;
      }
      case 1:
        return number() + optSp() + ".." + optSp() + number();
      case 2:
        return unsignedNumber() + optSp() + ":" + optSp() + unsignedNumber();
      case 3:
        return number() + optSp() + "%";
      case 4:
        return oneOf({"\"\"", "\"hi\"", "\"a \\\"q\\\" b\"", "\"tab\\there\"", "\"raw\ttab\"",
                      "\"back\\\\slash\"", "\"nl\\n\"", "\"\xc3\xbcn\xc3\xaf\"",
                      "\"semi; {brace} -> (1, 2)\""});
      case 5: {
        std::string v = "(" + optSp() + number();
        for (int i = pick(0, 3); i > 0; --i) v += optSp() + "," + optSp() + number();
        return v + optSp() + ")";
      }
      case 6:
        return "->";
      default:
        return word();
    }
  }

  std::string csg(int depth) {
    std::string e;
    if (depth >= 3 || coin(0.35)) {
      e = word();
    } else {
      e = csg(depth + 1) + optSp() + oneOf({"+", "-", "*"}) + optSp() + csg(depth + 1);
    }
    if (coin(0.25)) e = "(" + optSp() + e + optSp() + ")";
    return e;
  }

  std::string comment() {
    std::string id = "<" + std::to_string(nextComment_++) + ">";
    std::string text = std::string(oneOf({"// ", "//", "//\t", "//  "})) + id;
    if (coin(0.3)) text += oneOf({" some words", " { not a block", " \"not a string", "\t//"});
    comments.push_back(text);
    return text + (coin(0.3) ? oneOf({" ", "\t", "   "}) : "");
  }

  // One statement, without the end of its line; its block may span lines.
  void stmt(std::string& out, int depth, bool inLine) {
    if (coin(0.15)) {
      out += "display" + sp() + csg(0);
      if (coin(0.4)) {
        out += sp() + word();
        for (int i = pick(0, 2); i > 0; --i) out += sp() + value();
      }
      return;
    }
    out += word();
    if (coin(0.25)) out += sp() + word() + optSp() + "=";
    for (int i = pick(0, 4); i > 0; --i) out += sp() + value();
    if (depth >= 3 || !coin(0.3)) return;
    out += optSp() + "{";
    if (inLine || coin(0.3)) {  // on one line
      int n = pick(0, 3);
      for (int i = 0; i < n; ++i) {
        out += i ? optSp() + ";" + optSp() : optSp();
        stmt(out, depth + 1, true);
      }
      if (coin(0.2)) out += optSp() + ";";
      out += optSp() + "}";
      return;
    }
    if (coin(0.1)) out += optSp() + ";";
    if (coin(0.3)) out += sp() + comment();
    out += nl_;
    body(out, depth + 1);
    out += indent() + "}";
  }

  // Blank lines, comment lines and `;` lines between statements.
  void gap(std::string& out) {
    for (int i = pick(0, 3); i > 0; --i) {
      switch (pick(0, 3)) {
        case 0:
          out += nl_;
          break;
        case 1:
          out += indent() + nl_;
          break;
        case 2:
          out += indent() + comment() + nl_;
          break;
        default:
          out += indent() + ";" + nl_;
      }
    }
  }

  void body(std::string& out, int depth) {
    for (int i = pick(0, depth ? 3 : 6); i > 0; --i) {
      gap(out);
      out += indent();
      stmt(out, depth, false);
      while (coin(0.2)) {
        out += optSp() + ";" + optSp();
        stmt(out, depth, false);
      }
      if (coin(0.2)) out += optSp() + ";";
      if (coin(0.3)) out += sp() + comment();
      out += nl_;
    }
    gap(out);
  }
};

TEST(FormatRandom, KeepsTreeCommentsAndIsIdempotent) {
  const int kScripts = 1000;
  ScriptGen gen(20240611);
  for (int n = 0; n < kScripts; ++n) {
    std::string src = gen.script();
    ASSERT_TRUE(formatsCleanly(src)) << "random script " << n;
    std::string out = fmtText(src);
    size_t at = 0;
    for (const auto& c : gen.comments) {
      size_t found = out.find(c, at);
      ASSERT_NE(found, std::string::npos)
          << "random script " << n << ": comment '" << c << "' lost or out of order\n--- input\n"
          << src << "--- formatted\n"
          << out;
      at = found + c.size();
    }
  }
}

// ------------------------------------------------------------------ files

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Golden pairs: tests/fmt/NAME.in.ctl formats to tests/fmt/NAME.out.ctl.
TEST(FormatGolden, Pairs) {
  fs::path dir = fs::path(CTL_TEST_DATA) / "fmt";
  int pairs = 0;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      std::string name = e.path().filename().string();
      const std::string suffix = ".in.ctl";
      if (name.size() <= suffix.size() ||
          name.compare(name.size() - suffix.size(), suffix.size(), suffix))
        continue;
      fs::path want = dir / (name.substr(0, name.size() - suffix.size()) + ".out.ctl");
      ASSERT_TRUE(fs::exists(want)) << "no expected output " << want;
      std::string in = readFile(e.path());
      EXPECT_EQ(fmtText(in), readFile(want)) << e.path();
      EXPECT_TRUE(formatsCleanly(in)) << e.path();
      ++pairs;
    }
  }
  std::cout << "[ golden   ] " << pairs << " pairs in " << dir.string() << "\n";
  SUCCEED();
}

// Every script in the repository is already formatted, except formatter inputs
// (*.in.ctl, messy on purpose) and scripts that do not parse (diagnostics tests).
TEST(FormatRepo, EveryScriptIsFormatted) {
  fs::path root = fs::weakly_canonical(fs::path(CTL_TEST_DATA) / "..");
  std::vector<fs::path> files;
  auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied);
  for (; it != fs::recursive_directory_iterator(); ++it) {
    std::string name = it->path().filename().string();
    if (it->is_directory()) {
      if (name.rfind("build", 0) == 0 || name.rfind(".", 0) == 0) it.disable_recursion_pending();
      continue;
    }
    const std::string in = ".in.ctl";
    if (it->path().extension() != ".ctl") continue;
    if (name.size() > in.size() && name.compare(name.size() - in.size(), in.size(), in) == 0)
      continue;
    files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  int checked = 0;
  for (const auto& f : files) {
    std::string text = readFile(f);
    Parsed p = parseText(text, f.string());
    if (!p.errors.empty()) {
      std::cout << "[ skipped  ] " << fs::relative(f, root).string() << " (does not parse)\n";
      continue;
    }
    EXPECT_EQ(format(p.tree), text) << f << " is not formatted (run ctl fmt on it)";
    EXPECT_TRUE(formatsCleanly(text)) << f;
    ++checked;
  }
  std::cout << "[ scripts  ] " << checked << " .ctl files checked under " << root.string()
            << (files.empty() ? " (none yet)" : "") << "\n";
  SUCCEED();
}

}  // namespace
}  // namespace ctl

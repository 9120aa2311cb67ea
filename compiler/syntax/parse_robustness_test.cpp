// The front end on hostile input: every bad input here must come back from
// ctl::parse with the right diagnostic (message, line, column), never a crash or a
// hang. tests/fuzz/ runs the same entry point under libFuzzer.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/syntax/ast_equal.h"
#include "compiler/syntax/parse.h"

namespace ctl {
namespace {

struct Parsed {
  std::unique_ptr<SourceFile> file;
  Diagnostics diags;
  ast::File tree;

  std::vector<const Diagnostic*> errors() const {
    std::vector<const Diagnostic*> out;
    for (const auto& d : diags.all())
      if (d.severity == Severity::Error) out.push_back(&d);
    return out;
  }
};

int codePoints(std::string_view s) {
  return int(base::utf8CodePoints(s));
}

std::string describe(const Parsed& p) {
  std::string out;
  for (const auto& d : p.diags.all()) {
    std::string one = Diagnostics::render(d);
    out += one.size() > 2000 ? one.substr(0, 2000) + "...\n" : one;
  }
  return out.empty() ? "(no diagnostics)" : out;
}

// What holds for every diagnostic of every input: it points inside the file (a column
// may be one past the end of its line, for end of line and end of file) and its
// message is valid UTF-8 even when the script was not.
void expectSane(const Parsed& p) {
  const bool utf8 = isValidUtf8(p.file->text);
  std::function<void(const Diagnostic&)> check = [&](const Diagnostic& d) {
    EXPECT_TRUE(isValidUtf8(d.message)) << "message is not UTF-8: " << d.message.substr(0, 200);
    if (d.range.valid()) {
      ASSERT_EQ(d.range.file, p.file.get());
      ASSERT_LE(d.range.line, p.file->lineCount()) << d.message.substr(0, 200);
      EXPECT_GE(d.range.col, 1) << d.message.substr(0, 200);
      if (utf8) {
        EXPECT_LE(d.range.col, codePoints(p.file->line(d.range.line)) + 1)
            << d.message.substr(0, 200);
      }
    }
    for (const auto& n : d.notes) check(n);
  };
  for (const auto& d : p.diags.all()) check(d);
}

std::unique_ptr<Parsed> parseText(std::string text, const ParseLimits& limits = {}) {
  auto p = std::make_unique<Parsed>();
  p->file = std::make_unique<SourceFile>("test.ctl", std::move(text));
  p->tree = parse(*p->file, p->diags, limits);
  expectSane(*p);
  return p;
}

::testing::AssertionResult errorAt(const Diagnostic* d, std::string_view msg, int line, int col) {
  if (!d) return ::testing::AssertionFailure() << "no such error";
  if (d->message.find(msg) == std::string::npos || d->range.line != line || d->range.col != col)
    return ::testing::AssertionFailure()
           << "expected '" << msg << "' at " << line << ":" << col << ", got '"
           << d->message.substr(0, 200) << "' at " << d->range.line << ":" << d->range.col;
  return ::testing::AssertionSuccess();
}

// Exactly one error, with `msg` in its message, at line:col.
::testing::AssertionResult onlyError(const Parsed& p, std::string_view msg, int line, int col) {
  auto errors = p.errors();
  if (errors.size() != 1)
    return ::testing::AssertionFailure() << "expected one error, got " << errors.size() << ":\n"
                                         << describe(p);
  return errorAt(errors[0], msg, line, col);
}

std::string repeat(std::string_view s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

// Leaves of a display expression, without recursion (the tree is 4096 deep).
size_t csgLeaves(const ast::Csg* root) {
  size_t leaves = 0;
  std::vector<const ast::Csg*> todo{root};
  while (!todo.empty()) {
    const ast::Csg* c = todo.back();
    todo.pop_back();
    if (!c) continue;
    if (c->op == ast::Csg::Op::Leaf) ++leaves;
    todo.push_back(c->left.get());
    todo.push_back(c->right.get());
  }
  return leaves;
}

const char* const kBareEqualsMessage = "unexpected '='";

// ------------------------------------------------------------------ empty input

TEST(ParseRobustness, EmptyFile) {
  auto p = parseText("");
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  EXPECT_TRUE(p->tree.stmts.empty());
  EXPECT_EQ(p->tree.source, p->file.get());
}

TEST(ParseRobustness, OnlyComments) {
  auto p = parseText("// one\n// two\r\n\n   // three");
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  EXPECT_TRUE(p->tree.stmts.empty());
  EXPECT_EQ(p->tree.trailingComments,
            (std::vector<std::string>{"// one", "// two", "", "// three"}));
}

TEST(ParseRobustness, OnlySeparatorsAndBlanks) {
  auto p = parseText("\n\n ; ;;\t\n\r\n  ");
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  EXPECT_TRUE(p->tree.stmts.empty());
}

// ------------------------------------------------------------------ deep nesting

TEST(ParseRobustness, Braces10000Deep) {
  auto p = parseText(repeat("a {\n", 10000) + repeat("}\n", 10000));
  EXPECT_TRUE(onlyError(*p, "nesting deeper than 64 levels", 65, 3));
  EXPECT_TRUE(p->tree.stmts.empty());
}

TEST(ParseRobustness, Parens10000Deep) {
  auto p = parseText("a " + repeat("(", 10000) + "1" + repeat(")", 10000));
  EXPECT_TRUE(onlyError(*p, "nesting deeper than 64 levels", 1, 3 + 64));
}

TEST(ParseRobustness, CsgParens10000Deep) {
  auto p = parseText("display " + repeat("(", 10000) + "a" + repeat(")", 10000) + "\n");
  EXPECT_TRUE(onlyError(*p, "nesting deeper than 64 levels", 1, 9 + 64));
}

TEST(ParseRobustness, DeepestAllowedNestingParses) {
  auto braces = parseText(repeat("a {\n", 64) + repeat("}\n", 64));
  EXPECT_TRUE(braces->diags.all().empty()) << describe(*braces);
  int depth = 0;
  for (const auto* s = braces->tree.stmts.data(); s && s->block; ++depth)
    s = s->block->stmts.empty() ? nullptr : s->block->stmts.data();
  EXPECT_EQ(depth, 64);

  // The costliest bracket for the parser: three rules per '(' in 'a + b * ('.
  auto mixed = parseText(repeat("a {\n", 32) + "display " + repeat("a + b * (", 32) + "c" +
                         repeat(")", 32) + "\n" + repeat("}\n", 32));
  EXPECT_TRUE(mixed->diags.all().empty()) << describe(*mixed);
}

// Each limit at its value and one past it (docs/language.md, "Limits").
TEST(ParseRobustness, NestingOnePastTheLimit) {
  auto braces = parseText(repeat("a {\n", 65) + repeat("}\n", 65));
  EXPECT_TRUE(onlyError(*braces, "nesting deeper than 64 levels of '{' and '('", 65, 3));
  auto parens = parseText("a " + repeat("(", 65) + "1" + repeat(")", 65) + "\n");
  EXPECT_TRUE(onlyError(*parens, "nesting deeper than 64 levels of '{' and '('", 1, 3 + 64));
}

TEST(ParseRobustness, CsgDepthAtTheLimitAndOnePast) {
  auto at = parseText("display " + repeat("(", 64) + "a" + repeat(")", 64) + "\n");
  EXPECT_TRUE(at->diags.all().empty()) << describe(*at);
  ASSERT_EQ(at->tree.stmts.size(), 1u);
  EXPECT_EQ(csgLeaves(at->tree.stmts[0].csg.get()), 1u);
  auto past = parseText("display " + repeat("(", 65) + "a" + repeat(")", 65) + "\n");
  EXPECT_TRUE(onlyError(*past, "nesting deeper than 64 levels", 1, 9 + 64));
  EXPECT_EQ(past->errors()[0]->code, "too-deep");
}

TEST(ParseRobustness, FileAtTheSizeLimit) {
  ParseLimits limits;
  limits.maxFileBytes = 40;
  auto p = parseText(repeat("a 1\n", 10), limits);
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  EXPECT_EQ(p->tree.stmts.size(), 10u);
  auto past = parseText(repeat("a 1\n", 10) + "\n", limits);
  EXPECT_TRUE(onlyError(*past, "file is 41 bytes; the limit is 40 bytes", 0, 0));
}

// A large file is parsed in windows of statements (compiler/syntax/parse.cpp): what
// crosses a window's edge — comments above a statement, blank lines, a statement's
// line — is as it is in a small file.
TEST(ParseRobustness, WindowsKeepCommentsAndLines) {
  std::string text;
  const int n = 20000;
  for (int i = 0; i < n; ++i)
    text += "// above " + std::to_string(i) + "\n\nobject o" + std::to_string(i) +
            " = ball { at (1, 2) }  // after\n";
  auto p = parseText(text + "// the end\n");
  ASSERT_TRUE(p->diags.all().empty()) << describe(*p);
  ASSERT_EQ(p->tree.stmts.size(), size_t(n));
  for (int i = 0; i < n; ++i) {
    const ast::Stmt& s = p->tree.stmts[i];
    ASSERT_EQ(s.binding, "o" + std::to_string(i));
    ASSERT_EQ(s.range.line, 3 * i + 3);
    const std::vector<std::string> above = {"// above " + std::to_string(i), ""};
    ASSERT_EQ(s.leadingComments, above) << "statement " << i;
    ASSERT_EQ(s.trailingComment, "// after");
  }
  EXPECT_EQ(p->tree.trailingComments, std::vector<std::string>{"// the end"});
}

// A syntax error deep in a large file: one error, at its place, as in a small file.
TEST(ParseRobustness, ErrorFarIntoALargeFile) {
  std::string text = repeat("cast c = ball { at (1, 2) }\n", 30000) + "cast = ball\n" +
                     repeat("cast c = ball { at (1, 2) }\n", 30000);
  auto p = parseText(text);
  EXPECT_TRUE(onlyError(*p, kBareEqualsMessage, 30001, 6));
  EXPECT_TRUE(p->tree.stmts.empty());
}

// Diagnostics of every kind far into a file of many windows, each at its line and
// column and in the file's order: the pre-scan's (an unmatched '}'), the parser's (in
// windows far apart, each parsed again on its own) and the tree builder's (a number
// too large, an unknown escape, in a file that parses).
TEST(ParseRobustness, DiagnosticsInLaterWindowsKeepTheirPlaces) {
  const std::string ok = "cast c = ball { at (1, 2) }\n";  // 13 tokens a line
  // A window is ~320 of these lines; one parsed again after an error ~5000.
  std::string text = repeat(ok, 3000) + "}\n" + repeat(ok, 3000) + "cast = ball\n" +
                     repeat(ok, 12000) + "cast = ball\n" + repeat(ok, 100);
  auto p = parseText(text);
  auto errors = p->errors();
  ASSERT_EQ(errors.size(), 3u) << describe(*p);
  EXPECT_TRUE(errorAt(errors[0], "unmatched '}'", 3001, 1));
  EXPECT_TRUE(errorAt(errors[1], kBareEqualsMessage, 6002, 6));
  EXPECT_TRUE(errorAt(errors[2], kBareEqualsMessage, 18003, 6));

  std::string built = repeat(ok, 3000) + "cast c = ball { at (1e999, 2) }\n" + repeat(ok, 3000) +
                      "cast c = ball { label \"a\\qb\" }\n" + repeat(ok, 3000);
  auto q = parseText(built);
  auto builtErrors = q->errors();
  ASSERT_EQ(builtErrors.size(), 2u) << describe(*q);
  EXPECT_TRUE(errorAt(builtErrors[0], "number 1e999 is too large", 3001, 21));
  EXPECT_TRUE(errorAt(builtErrors[1], "unknown escape '\\q'", 6002, 23));
}

// The windows are parsed and built on as many threads as there are (parse.cpp,
// quickWindows): the tree, its comments and the diagnostics are the same on one thread
// as on several, and as a file's windows parsed one after another.
TEST(ParseRobustness, TheTreeIsTheSameWhateverTheThreadCount) {
  std::string text;
  for (int i = 0; i < 6000; ++i) {
    text += "// member " + std::to_string(i) + "\n";
    text +=
        "cast c" + std::to_string(i) + " = ball { at (" + std::to_string(i) + ", 2) }  // here\n";
    if (i % 1500 == 700) text += "cast c = ball { at (1e999, 2) }\n";  // a builder's error
    if (i % 2000 == 999) text += "\n\n";
  }
  text += "// the end\n";
  auto describeAll = [](const Parsed& p) {
    std::string out;
    for (const auto& d : p.diags.all()) out += Diagnostics::render(d) + "\n";
    return out;
  };
  std::unique_ptr<Parsed> one, many;
  {
    tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
    one = parseText(text);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    many = parseText(text);
  }
  ASSERT_EQ(one->errors().size(), 4u) << describe(*one);
  EXPECT_EQ(describeAll(*one), describeAll(*many));
  EXPECT_TRUE(sameTree(one->tree, many->tree)) << firstDifference(one->tree, many->tree);
  // The tree itself: the comments in their places, the statements in the file's order.
  ASSERT_EQ(many->tree.stmts.size(), 6004u);  // with the four of the builder's errors
  EXPECT_EQ(many->tree.stmts.back().binding, "c5999");
  const ast::Stmt* s4321 = nullptr;
  for (const auto& s : many->tree.stmts)
    if (s.binding == "c4321") s4321 = &s;
  ASSERT_TRUE(s4321);
  EXPECT_EQ(s4321->leadingComments, std::vector<std::string>{"// member 4321"});
  EXPECT_EQ(s4321->trailingComment, "// here");
  EXPECT_EQ(many->tree.trailingComments, std::vector<std::string>{"// the end"});
}

// A line of statements joined by ';' is cut into windows too (after a ';' outside any
// bracket): an error far along it is at its column, and a comment after a ';' stays
// the trailing comment of the statement before it.
TEST(ParseRobustness, OneLongLineIsCutAfterSemicolons) {
  const std::string ok = "cast c = ball { at (1, 2) }; ";  // 29 bytes, 13 tokens
  const size_t reps = 6000;                                // a window every ~1260
  auto p = parseText(repeat(ok, reps) + "a 1; // the end\nb 2\n");
  ASSERT_TRUE(p->diags.all().empty()) << describe(*p);
  ASSERT_EQ(p->tree.stmts.size(), reps + 2);
  EXPECT_EQ(p->tree.stmts[reps].head, "a");
  EXPECT_EQ(p->tree.stmts[reps].trailingComment, "// the end");
  EXPECT_EQ(p->tree.stmts[reps - 1].range.col, int(29 * (reps - 1) + 1));
  EXPECT_EQ(p->tree.stmts[reps + 1].range.line, 2);

  auto bad = parseText(repeat(ok, 5000) + "cast = ball; " + repeat(ok, 1000));
  EXPECT_TRUE(onlyError(*bad, kBareEqualsMessage, 1, 29 * 5000 + 6));
  EXPECT_TRUE(bad->tree.stmts.empty());
}

// Error recovery deletes the unexpected '}' and keeps the block open, so the
// bracket count of the pre-scan stays low while the parser nests ever deeper.
// This overflowed the stack before the parser bounded its own depth.
TEST(ParseRobustness, RecoveryThatDropsClosersCannotNestWithoutBound) {
  auto p = parseText(repeat("x {display } a\n", 100000));
  auto errors = p->errors();
  ASSERT_FALSE(errors.empty());
  EXPECT_TRUE(errorAt(errors.front(), "unexpected '}'", 1, 12));
  const Diagnostic* deep = errors.back();
  EXPECT_NE(deep->message.find("nesting deeper than 64 levels"), std::string::npos) << describe(*p);
  EXPECT_EQ(deep->code, "too-deep");
  EXPECT_GT(deep->range.line, 64);
  EXPECT_LT(deep->range.line, 1000);
  EXPECT_TRUE(p->tree.stmts.empty());
}

// ------------------------------------------------------------------ long CSG

TEST(ParseRobustness, Csg100000Terms) {
  std::string text = "display a";
  for (int i = 1; i < 100000; ++i) text += i % 3 == 0 ? " * a" : i % 3 == 1 ? " + a" : " - a";
  auto p = parseText(text + "\n");
  // Terms are 4 columns apart from column 9; the 4097th is the first too many.
  EXPECT_TRUE(onlyError(*p, "display expression has more than 4096 terms", 1, 9 + 4 * 4096));
}

TEST(ParseRobustness, CsgAtTheTermLimitParses) {
  auto p = parseText("display a" + repeat(" + a", 4095) + "\n");
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  ASSERT_EQ(p->tree.stmts.size(), 1u);
  EXPECT_EQ(csgLeaves(p->tree.stmts[0].csg.get()), 4096u);
}

// ------------------------------------------------------------------ numbers

TEST(ParseRobustness, HugeNumbersAreTooLarge) {
  auto p = parseText(
      "a 1e999\n"
      "b (1, -1e400)\n"
      "c 1e999..2\n"
      "d 2..1e999\n"
      "e 1e999:3\n"
      "f 1e999%\n"
      "g 1e99999999999999999999\n"
      "h 1.7976931348623157e308 1e-999\n");
  auto errors = p->errors();
  ASSERT_EQ(errors.size(), 7u) << describe(*p);
  EXPECT_TRUE(errorAt(errors[0], "number 1e999 is too large", 1, 3));
  EXPECT_TRUE(errorAt(errors[1], "number -1e400 is too large", 2, 7));
  EXPECT_TRUE(errorAt(errors[2], "too large", 3, 3));
  EXPECT_TRUE(errorAt(errors[3], "too large", 4, 6));
  EXPECT_TRUE(errorAt(errors[4], "too large", 5, 3));
  EXPECT_TRUE(errorAt(errors[5], "too large", 6, 3));
  EXPECT_TRUE(errorAt(errors[6], "too large", 7, 3));
  for (const auto* e : errors) EXPECT_EQ(e->code, "number-range");
  // The largest double is fine; a tiny one underflows to zero without a word.
  ASSERT_EQ(p->tree.stmts.size(), 8u);
  EXPECT_EQ(p->tree.stmts[7].values.at(0).number, 1.7976931348623157e308);
  EXPECT_EQ(p->tree.stmts[7].values.at(1).number, 0.0);
}

TEST(ParseRobustness, NumberWith10000Digits) {
  auto p = parseText("a " + repeat("9", 10000) + "\nb 0." + repeat("0", 9999) + "1\nc 1." +
                     repeat("0", 10000) + "\n");
  EXPECT_TRUE(onlyError(*p, "is too large", 1, 3));
  ASSERT_EQ(p->tree.stmts.size(), 3u);
  EXPECT_EQ(p->tree.stmts[1].values.at(0).number, 0.0);
  EXPECT_EQ(p->tree.stmts[2].values.at(0).number, 1.0);
  EXPECT_EQ(p->tree.stmts[2].values.at(0).text.size(), 10002u);  // spelling kept for ctl fmt
}

// nan and inf are words to the grammar; the checker rejects them where a number is due.
TEST(ParseRobustness, NanAndInfAreWords) {
  auto p = parseText("a nan inf NaN Infinity INF\n");
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  ASSERT_EQ(p->tree.stmts.size(), 1u);
  ASSERT_EQ(p->tree.stmts[0].values.size(), 5u);
  for (const auto& v : p->tree.stmts[0].values) EXPECT_EQ(v.kind, ast::Value::Kind::Word);

  auto negative = parseText("b -inf\n");
  ASSERT_FALSE(negative->errors().empty());
  EXPECT_TRUE(errorAt(negative->errors()[0], "unexpected 'inf'", 1, 4));

  auto vector = parseText("c (nan, 1)\n");
  ASSERT_FALSE(vector->errors().empty());
  EXPECT_TRUE(errorAt(vector->errors()[0], "found 'nan'", 1, 4));
}

// ------------------------------------------------------------------ UTF-8

struct BadUtf8 {
  const char* name;
  std::string text;
  int line, col;
  const char* byte;
};

TEST(ParseRobustness, InvalidUtf8IsOneErrorAtItsPlace) {
  const BadUtf8 cases[] = {
      {"lone 0xff", "a 1\nb \"\xc3\xa9\" \xff\n", 2, 7, "0xff"},
      {"lone 0xfe after an emoji", "a\n\nb \"\xf0\x9f\x98\x80\" \xfe", 3, 7, "0xfe"},
      {"lone continuation byte", "a \x80", 1, 3, "0x80"},
      {"truncated at end of file", "a \xe2\x82", 1, 3, "0xe2"},
      {"truncated before a space", "a \xe2\x82 b\n", 1, 3, "0xe2"},
      {"truncated 4-byte", "a \"\xf0\x9f\x98\"\n", 1, 4, "0xf0"},
      {"overlong 2-byte '/'", "a \xc0\xaf\n", 1, 3, "0xc0"},
      {"overlong 2-byte NUL", "a \xc1\x80\n", 1, 3, "0xc1"},
      {"overlong 3-byte", "a \xe0\x80\xaf\n", 1, 3, "0xe0"},
      {"overlong 4-byte", "a \xf0\x80\x80\xaf\n", 1, 3, "0xf0"},
      {"high surrogate", "a \xed\xa0\x80\n", 1, 3, "0xed"},
      {"low surrogate in a string", "s \"ok \xed\xbf\xbf\"\n", 1, 7, "0xed"},
      {"above U+10FFFF", "a \xf4\x90\x80\x80\n", 1, 3, "0xf4"},
      {"0xf5 lead byte", "a \xf5\x80\x80\x80\n", 1, 3, "0xf5"},
      {"in a comment", "a 1 // caf\xe9\n", 1, 11, "0xe9"},
      {"after CRLF lines", "a 1\r\nb 2\r\n\xff\r\n", 3, 1, "0xff"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    auto p = parseText(c.text);
    EXPECT_TRUE(onlyError(*p, "invalid UTF-8", c.line, c.col));
    if (!p->errors().empty()) {
      EXPECT_NE(p->errors()[0]->message.find(c.byte), std::string::npos) << p->errors()[0]->message;
      EXPECT_EQ(p->errors()[0]->code, "invalid-utf8");
    }
    EXPECT_TRUE(p->tree.stmts.empty());
  }
}

TEST(ParseRobustness, ColumnsCountCodePoints) {
  // a=1 ' '=2 '"'=3 é=4 😀=5 '"'=6 ' '=7 '}'=8
  auto p = parseText("a \"\xc3\xa9\xf0\x9f\x98\x80\" }\n");
  ASSERT_FALSE(p->errors().empty());
  EXPECT_TRUE(errorAt(p->errors()[0], "unmatched '}'", 1, 8));

  auto letter = parseText("x 1\na \xc3\xa9\n");
  EXPECT_TRUE(onlyError(*letter, "unexpected character '\xc3\xa9'", 2, 3));

  // Noncharacters and the last code point are valid UTF-8: no error at all.
  auto edge = parseText("a \"\xef\xbf\xbe\xef\xbf\xbf\xf4\x8f\xbf\xbf\"\n");
  EXPECT_TRUE(edge->diags.all().empty()) << describe(*edge);
}

TEST(ParseRobustness, MessagesStayValidUtf8) {
  // A long unexpected string is shortened in the message, not inside a character.
  auto p = parseText("a 1 {\n} " + std::string("\"") + repeat("\xc3\xa9", 40) + "\"\n");
  ASSERT_FALSE(p->errors().empty());
  EXPECT_NE(p->errors()[0]->message.find("..."), std::string::npos) << describe(*p);

  // An unknown escape of a non-ASCII character names the whole character.
  auto esc = parseText("a \"x\\\xc3\xa9y\"\n");
  EXPECT_TRUE(onlyError(*esc, "unknown escape '\\\xc3\xa9'", 1, 3));
}

// ------------------------------------------------------------------ garbage

TEST(ParseRobustness, RandomBytes) {
  std::mt19937 rng(1);
  for (int round = 0; round < 20; ++round) {
    std::string text(4096 * (round + 1), '\0');
    for (auto& c : text) c = static_cast<char>(rng() & 0xff);
    auto p = parseText(std::move(text));
    EXPECT_TRUE(p->diags.hasErrors());
    EXPECT_TRUE(p->tree.stmts.empty());
  }
}

TEST(ParseRobustness, RandomAsciiBytes) {
  std::mt19937 rng(2);
  for (int round = 0; round < 20; ++round) {
    std::string text(4096 * (round + 1), '\0');
    for (auto& c : text) c = static_cast<char>(rng() & 0x7f);
    auto p = parseText(std::move(text));
    EXPECT_TRUE(p->diags.hasErrors());
    EXPECT_LE(p->errors().size(), 21u);  // the limit, plus one fatal error
  }
}

// Random sequences of the grammar's own tokens reach the parser and its recovery.
TEST(ParseRobustness, RandomTokenSoup) {
  const char* vocab[] = {"a", "display", "1",  "-2.5e3", "\"s\"", "{",      "}",    "(",
                         ")", ",",       "..", ":",      "%",     "->",     "=",    "*",
                         "+", "-",       ";",  "\n",     " ",     "// c\n", "\r\n", "1e999"};
  std::mt19937 rng(3);
  for (int round = 0; round < 500; ++round) {
    std::string text;
    size_t n = rng() % 400;
    for (size_t i = 0; i < n; ++i) {
      text += vocab[rng() % std::size(vocab)];
      if (rng() % 2) text += ' ';
    }
    auto p = parseText(text);
    if (HasFailure()) {
      ADD_FAILURE() << "input: " << text;
      return;
    }
  }
}

TEST(ParseRobustness, NulBytes) {
  auto p = parseText(std::string("a \0 b\n", 6));
  EXPECT_TRUE(onlyError(*p, "unexpected control character U+0000", 1, 3));

  auto nuls = parseText(std::string(1 << 20, '\0'));
  auto errors = nuls->errors();
  ASSERT_FALSE(errors.empty());
  EXPECT_TRUE(errorAt(errors[0], "U+0000", 1, 1));
  EXPECT_TRUE(errorAt(errors[1], "U+0000", 1, 2));
  EXPECT_LE(errors.size(), 20u);  // the rest are counted, not kept
}

// ------------------------------------------------------------------ large files

const char* kStatements =
    "cast chief = robot { mass 40 }\n"
    "path chief on floor {\n"
    "  accelerate 12 frames to 4.0  // a comment\n"
    "  turn 45% over 1..2 at 3:4 -> (1, -2.5, 3e2) \"label \\\"q\\\"\"\n"
    "}\n"
    "display head2 * (head - head5) - head3\n"
    "\n";

TEST(ParseRobustness, TenMegabyteFile) {
  std::string text;
  size_t reps = 0;
  while (text.size() < (10u << 20)) {
    text += kStatements;
    ++reps;
  }
  auto p = parseText(std::move(text));
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  EXPECT_EQ(p->tree.stmts.size(), 3 * reps);
  ASSERT_FALSE(p->tree.stmts.empty());
  EXPECT_EQ(p->tree.stmts.back().head, "display");
  EXPECT_EQ(p->tree.stmts.back().range.line, int(7 * reps - 1));
}

TEST(ParseRobustness, TenMegabyteSingleLine) {
  std::string text;
  size_t reps = 0;
  while (text.size() < (10u << 20)) {
    text += "cast chief = robot { mass 40 }; caption chief \"a caption of some length\" 2.5; ";
    ++reps;
  }
  auto p = parseText(text);
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  EXPECT_EQ(p->tree.stmts.size(), 2 * reps);

  // An error at the end of a 10 MB line: the column is right and rendering is short.
  std::string longString = "a \"" + std::string(10u << 20, 'x') + "\" }";
  int col = static_cast<int>(longString.size());
  auto bad = parseText(std::move(longString));
  EXPECT_TRUE(onlyError(*bad, "unmatched '}'", 1, col));
  ASSERT_FALSE(bad->errors().empty());
  EXPECT_LT(Diagnostics::render(*bad->errors()[0]).size(), 1000u);
}

TEST(ParseRobustness, ManySyntaxErrorsAreCapped) {
  auto p = parseText(repeat("}\n", 1 << 18));
  auto errors = p->errors();
  ASSERT_FALSE(errors.empty());
  EXPECT_TRUE(errorAt(errors[0], "unmatched '}'", 1, 1));
  EXPECT_LE(errors.size(), 21u);
}

TEST(ParseRobustness, FileOverTheSizeLimit) {
  ParseLimits limits;
  limits.maxFileBytes = 16;
  auto p = parseText(repeat("a 1\n", 10), limits);
  auto errors = p->errors();
  ASSERT_EQ(errors.size(), 1u) << describe(*p);
  EXPECT_NE(errors[0]->message.find("file is 40 bytes; the limit is 16 bytes"), std::string::npos);
  EXPECT_EQ(errors[0]->code, "file-too-large");
}

// ------------------------------------------------------------------ strings, line ends

TEST(ParseRobustness, UnterminatedString) {
  auto p = parseText("a \"abc\nb 1\n");
  EXPECT_TRUE(onlyError(*p, "unterminated string", 1, 3));

  // The '\"' is an escape, so the string never ends; '\' and '"' are then bad characters.
  auto escapedQuote = parseText("x 1\na \"abc\\\"");
  ASSERT_FALSE(escapedQuote->errors().empty());
  EXPECT_TRUE(errorAt(escapedQuote->errors()[0], "unterminated string", 2, 3));

  auto atEnd = parseText("a \"");
  EXPECT_TRUE(onlyError(*atEnd, "unterminated string", 1, 3));
}

TEST(ParseRobustness, CrlfLineEndings) {
  auto p = parseText("a 1\r\nb { // open\r\n  c 2 // trailing\r\n}\r\n// last\r\n");
  EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
  ASSERT_EQ(p->tree.stmts.size(), 2u);
  ASSERT_TRUE(p->tree.stmts[1].block);
  const auto& b = *p->tree.stmts[1].block;
  EXPECT_EQ(b.openComment, "// open");
  ASSERT_EQ(b.stmts.size(), 1u);
  EXPECT_EQ(b.stmts[0].range.line, 3);
  EXPECT_EQ(b.stmts[0].range.col, 3);
  EXPECT_EQ(b.stmts[0].trailingComment, "// trailing");
  EXPECT_EQ(b.close.line, 4);
  EXPECT_EQ(p->tree.trailingComments, std::vector<std::string>{"// last"});

  auto bad = parseText("a 1\r\nb }\r\n");
  ASSERT_FALSE(bad->errors().empty());
  EXPECT_TRUE(errorAt(bad->errors()[0], "unmatched '}'", 2, 3));

  auto loneCr = parseText("a 1\rb 2\n");
  EXPECT_TRUE(onlyError(*loneCr, "unexpected control character U+000D", 1, 4));
}

// ------------------------------------------------------------------ fuzz seeds

// The seeds of tests/fuzz/corpus (*.seed: fuzz inputs, kept as written, not scripts for ctl fmt)
// are what their names say: valid_* and empty.seed
// parse without a word, broken_* have errors.
TEST(ParseRobustness, FuzzSeedsAreWhatTheirNamesSay) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(CTL_TEST_DATA) / "fuzz" / "corpus";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    auto p = parseText(text.str());
    if (name.rfind("broken_", 0) == 0) {
      EXPECT_TRUE(p->diags.hasErrors());
    } else {
      EXPECT_TRUE(name.rfind("valid_", 0) == 0 || name == "empty.seed");
      EXPECT_TRUE(p->diags.all().empty()) << describe(*p);
    }
    ++seeds;
  }
  EXPECT_GE(seeds, 12);
}

}  // namespace
}  // namespace ctl

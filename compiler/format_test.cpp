// Structural equality of syntax trees (ast_equal.h), used to prove that the
// formatter keeps the tree.
#include <gtest/gtest.h>

#include "compiler/ast_equal.h"
#include "compiler/parse.h"

namespace ctl {
namespace {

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

}  // namespace
}  // namespace ctl

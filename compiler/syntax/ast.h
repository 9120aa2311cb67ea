// The syntax tree of a .ctl script: plain structs with source ranges. Nothing
// past the front end sees ANTLR types (Kuzu: a plain transformer builds this).
//
// The grammar is uniform (see grammar/Ctl.g4): a statement is a head word, an
// optional `name =` binding, values and an optional block. The meaning of each
// statement is given by compiler/sema/forms/ (one file per entity).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/syntax/source.h"

namespace ctl::ast {

struct Value {
  enum class Kind { Number, String, Vector, Range, Ratio, Percent, Arrow, Word };
  Kind kind = Kind::Number;
  double number = 0;                   // Number, Percent; Range/Ratio: the first
  double second = 0;                   // Range/Ratio: the second
  std::vector<double> items;           // Vector
  std::string text;                    // Word: the word; String: the unescaped text;
                                       // Number: its spelling, kept for `ctl fmt`
  std::string secondText;              // Range/Ratio: the second number's spelling
  std::vector<std::string> itemTexts;  // Vector: spellings
  SourceRange range;

  bool isWord(const char* w) const { return kind == Kind::Word && text == w; }
};

struct Csg {
  enum class Op { Leaf, Union, Intersection, Difference };
  Op op = Op::Leaf;
  std::string name;  // Leaf
  std::unique_ptr<Csg> left, right;
  bool parenthesized = false;  // kept so `ctl fmt` writes what the user wrote
  SourceRange range;
};

struct Block;

struct Stmt {
  std::string head;
  SourceRange headRange;
  std::string binding;  // `cast chief = robot`: "chief"; empty when absent
  SourceRange bindingRange;
  SourceRange equalsRange;  // the binding's '='
  std::vector<Value> values;
  std::unique_ptr<Csg> csg;  // `display` statements only
  std::unique_ptr<Block> block;
  SourceRange range;  // the whole statement

  // Layout kept for `ctl fmt`: comments above, one per entry ("" = blank line).
  std::vector<std::string> leadingComments;
  std::string trailingComment;           // after the statement on its line
  size_t firstToken = 0, lastToken = 0;  // token indices in its parse window, to place comments
};

struct Block {
  std::vector<Stmt> stmts;
  SourceRange open, close;
  bool inlineLayout = false;                 // `{ a 1; b 2 }` on one line
  std::vector<std::string> closingComments;  // comments before the '}'
  std::string openComment;                   // comment after the '{'
  size_t openToken = 0, closeToken = 0;
};

struct File {
  const SourceFile* source = nullptr;
  std::vector<Stmt> stmts;
  std::vector<std::string> trailingComments;  // after the last statement
};

}  // namespace ctl::ast

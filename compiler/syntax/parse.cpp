#include "compiler/syntax/parse.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string_view>
#include <thread>
#include <typeinfo>
#include <unordered_map>

#include "CtlLexer.h"
#include "CtlParser.h"
#include "antlr4-runtime.h"

namespace ctl {
namespace {

using antlr4::Token;
using ctlgen::CtlLexer;
using ctlgen::CtlParser;

// Reports the first invalid UTF-8 sequence; the ANTLR input stream would throw on it.
bool checkUtf8(const SourceFile& file, Diagnostics& diags) {
  const size_t n = file.text.size();
  int line = 1, col = 1;
  for (size_t i = 0; i < n;) {
    const auto c = static_cast<unsigned char>(file.text[i]);
    const size_t len = utf8SequenceLength(file.text, i);
    const bool ok = len > 0;
    if (!ok) {
      SourceRange r{&file, line, col, line, col + 1};
      diags.error(r, fmt::format("invalid UTF-8 (byte 0x{:02x}); scripts must be UTF-8 text", c),
                  DiagCode::InvalidUtf8);
      return false;
    }
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    i += len;
  }
  return true;
}

SourceRange tokenRange(const SourceFile& file, const Token* t) {
  if (!t) return {};
  int line = static_cast<int>(t->getLine());
  int col = static_cast<int>(t->getCharPositionInLine()) + 1;
  int len = 1;
  if (t->getType() != Token::EOF && t->getStopIndex() >= t->getStartIndex())
    len = static_cast<int>(t->getStopIndex() - t->getStartIndex()) + 1;
  if (t->getType() == CtlLexer::NL) len = 1;
  return {&file, line, col, line, col + len};
}

// How a token type reads in a message.
std::string describeType(const antlr4::dfa::Vocabulary& vocab, size_t type) {
  switch (type) {
    case Token::EOF:
      return "end of file";
    case CtlLexer::NL:
      return "end of line";
    case CtlLexer::IDENT:
      return "a word";
    case CtlLexer::NUMBER:
      return "a number";
    case CtlLexer::STRING:
      return "a string";
    default:
      break;
  }
  std::string lit = vocab.getLiteralName(type);
  return lit.empty() ? vocab.getSymbolicName(type) : lit;
}

std::string describeToken(const Token* t) {
  if (!t || t->getType() == Token::EOF) return "end of file";
  if (t->getType() == CtlLexer::NL) return "end of line";
  std::string text = t->getText();
  if (text.size() > 30) {
    size_t cut = 27;  // not inside a UTF-8 sequence: messages stay valid UTF-8
    cut = base::utf8Floor(text, cut);
    text = text.substr(0, cut) + "...";
  }
  return "'" + text + "'";
}

std::string describeExpected(const antlr4::dfa::Vocabulary& vocab,
                             const antlr4::misc::IntervalSet& set, bool inCsg = false) {
  std::vector<std::string> names;
  // Inside a vector only a number (perhaps with its '-') can come next.
  if (set.contains(size_t(CtlLexer::NUMBER)) && !set.contains(size_t(CtlLexer::IDENT)) &&
      !set.contains(size_t(CtlLexer::STRING))) {
    names.push_back("a number");
    for (size_t t : set.toList())
      if (t != CtlLexer::NUMBER && vocab.getLiteralName(t) != "'-'")
        names.push_back(describeType(vocab, t));
    std::string out;
    for (size_t i = 0; i < names.size(); ++i) {
      if (i) out += i + 1 == names.size() ? " or " : ", ";
      out += names[i];
    }
    return out;
  }
  bool value = false;
  for (size_t t : set.toList()) {
    // In a display expression a word is a primitive's name.
    if (inCsg && t == CtlLexer::IDENT) {
      names.insert(names.begin(), "a primitive name");
      continue;
    }
    // The value alternatives read better as one word.
    if (t == CtlLexer::NUMBER || t == CtlLexer::STRING || t == CtlLexer::IDENT) {
      if (!value) names.push_back("a value");
      value = true;
      continue;
    }
    names.push_back(describeType(vocab, t));
  }
  if (names.empty()) return "something else";
  if (names.size() > 6) return "a statement, a value or a separator";
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

// The innermost open '{' or '(' on the rule stack, for "to close '{' at line 3".
const Token* openBracket(antlr4::ParserRuleContext* ctx) {
  for (; ctx; ctx = dynamic_cast<antlr4::ParserRuleContext*>(ctx->parent)) {
    if (auto* b = dynamic_cast<CtlParser::BlockContext*>(ctx)) return b->getStart();
    if (auto* v = dynamic_cast<CtlParser::VectorValueContext*>(ctx)) return v->getStart();
    if (auto* p = dynamic_cast<CtlParser::CsgParenContext*>(ctx)) return p->getStart();
  }
  return nullptr;
}

const char* const kBareEquals =
    "unexpected '=': a name comes between the statement's word and '=', as in 'cast chief = robot'";

bool inCsg(antlr4::Parser* p) {
  return dynamic_cast<CtlParser::CsgContext*>(p->getContext()) != nullptr;
}

// ANTLR's recovery, with our wording (the default messages are for grammar authors).
class ErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  // `quiet`: closers the pre-scan reported as unmatched (indices in this stream);
  // `reported`: whether this file has reported a syntax error (shared by the windows
  // of one file); `cut`: the stream's end is a window's, not the file's, and an error
  // there is where the window was cut, not the script's (the next window reads on).
  ErrorStrategy(const SourceFile& f, Diagnostics& d, std::set<size_t> quiet, bool& reported,
                bool cut)
      : file_(f), diags_(d), quiet_(std::move(quiet)), reported_(reported), cut_(cut) {}

 protected:
  void report(antlr4::Parser* p, const Token* at, std::string msg,
              const antlr4::misc::IntervalSet& expected) {
    if (cut_ && at && at->getType() == Token::EOF) return;
    // Past the limit, still one per file: callers see that this file failed.
    if (diags_.tooManyErrors() && reported_) return;
    // One error per statement: what recovery finds before the next separator is
    // most likely a consequence of the first error (and the same spot can be
    // reported twice).
    if (at && lastIndex_ != static_cast<size_t>(-1)) {
      bool separated = false;
      for (size_t i = lastIndex_ + 1; i <= at->getTokenIndex() && !separated; ++i) {
        const Token* t = p->getTokenStream()->get(i);
        separated = t->getType() == CtlLexer::NL || t->getText() == ";";
      }
      if (!separated) return;
    }
    if (at) lastIndex_ = at->getTokenIndex();
    if (at && quiet_.count(at->getTokenIndex())) return;  // reported as unmatched already
    reported_ = true;
    const Token* open = openBracket(p->getContext());
    std::string want = open ? (open->getText() == "{" ? "'}'" : "')'") : "";
    bool wanted = false;  // the closer of the innermost open bracket would fit here
    if (open)
      for (size_t t : expected.toList()) wanted |= p->getVocabulary().getLiteralName(t) == want;
    size_t type = at ? at->getType() : Token::EOF;
    bool lineOrFileEnd = type == Token::EOF || type == CtlLexer::NL;
    if (wanted && lineOrFileEnd) {
      // clox/Lua: "'}' expected (to close '{' at line 3)".
      msg = fmt::format("{} expected (to close '{}' at line {}) before {}", want, open->getText(),
                        open->getLine(), describeToken(at));
    }
    // Point at the open bracket when its closing one was expected here.
    bool note =
        wanted && (lineOrFileEnd || (at && (at->getText() == "}" || at->getText() == ")")) ||
                   msg.find(want) != std::string::npos);
    diags_.error(tokenRange(file_, at), std::move(msg), DiagCode::Syntax);
    if (note)
      diags_.note(tokenRange(file_, open), fmt::format("'{}' opened here", open->getText()));
  }

  void reportNoViableAlternative(antlr4::Parser* p,
                                 const antlr4::NoViableAltException& e) override {
    report(p, e.getOffendingToken(),
           fmt::format("unexpected {}", describeToken(e.getOffendingToken())),
           e.getExpectedTokens());
  }
  void reportInputMismatch(antlr4::Parser* p, const antlr4::InputMismatchException& e) override {
    if (e.getOffendingToken()->getText() == "=") {
      report(p, e.getOffendingToken(), kBareEquals, e.getExpectedTokens());
      return;
    }
    report(p, e.getOffendingToken(),
           fmt::format("expected {} but found {}",
                       describeExpected(p->getVocabulary(), e.getExpectedTokens(), inCsg(p)),
                       describeToken(e.getOffendingToken())),
           e.getExpectedTokens());
  }
  void reportFailedPredicate(antlr4::Parser* p,
                             const antlr4::FailedPredicateException& e) override {
    report(p, e.getOffendingToken(),
           fmt::format("unexpected {}", describeToken(e.getOffendingToken())),
           e.getExpectedTokens());
  }
  void reportUnwantedToken(antlr4::Parser* p) override {
    if (inErrorRecoveryMode(p)) return;
    beginErrorCondition(p);
    Token* t = p->getCurrentToken();
    auto expected = getExpectedTokens(p);
    if (t->getText() == "=") {
      report(p, t, kBareEquals, expected);
      return;
    }
    report(p, t,
           fmt::format("unexpected {}; expected {}", describeToken(t),
                       describeExpected(p->getVocabulary(), expected, inCsg(p))),
           expected);
  }
  void reportMissingToken(antlr4::Parser* p) override {
    if (inErrorRecoveryMode(p)) return;
    beginErrorCondition(p);
    Token* t = p->getCurrentToken();
    auto expected = getExpectedTokens(p);
    report(p, t,
           fmt::format("expected {} before {}",
                       describeExpected(p->getVocabulary(), expected, inCsg(p)), describeToken(t)),
           expected);
  }

 private:
  const SourceFile& file_;
  Diagnostics& diags_;
  const std::set<size_t> quiet_;
  size_t lastIndex_ = static_cast<size_t>(-1);
  bool& reported_;
  bool cut_;
};

// Catches anything ANTLR reports outside the strategy (it should not; kept so that
// nothing ever reaches the console listener).
class ErrorCollector : public antlr4::BaseErrorListener {
 public:
  ErrorCollector(const SourceFile& f, Diagnostics& d) : file_(f), diags_(d) {}
  void syntaxError(antlr4::Recognizer*, Token* t, size_t line, size_t col, const std::string& msg,
                   std::exception_ptr) override {
    if (diags_.tooManyErrors() && reported_) return;
    reported_ = true;
    SourceRange r = t ? tokenRange(file_, t)
                      : SourceRange{&file_, int(line), int(col) + 1, int(line), int(col) + 2};
    diags_.error(r, "syntax error: " + msg, DiagCode::Syntax);
  }

 private:
  const SourceFile& file_;
  Diagnostics& diags_;
  bool reported_ = false;
};

// ANTLR's recursive descent runs on the C++ stack. The token pre-scan bounds the
// nesting of well-formed brackets, but error recovery can drop a closer and keep its
// rule open ("x {display } a" repeated nests without end), so the parser also bounds
// the depth of its rule invocations. Thrown from rule entry, so no rule catches it.
struct TooDeep {};

// Prediction caches of one parse's own. ANTLR 4.9 shares one DFA between all the lexers
// (and one between all the parsers) of a grammar, and takes a lock on every character
// (every prediction) to read it: a tenth of a large script's parse. A DFA that one
// parse alone reads and writes needs no lock, and the parses of two threads share
// nothing. It is built as the generated code builds the shared one.
struct OwnDfa {
  std::vector<antlr4::dfa::DFA> decisions;
  antlr4::atn::PredictionContextCache contexts;

  explicit OwnDfa(const antlr4::atn::ATN& atn) {
    decisions.reserve(atn.getNumberOfDecisions());
    for (size_t i = 0; i < atn.getNumberOfDecisions(); ++i)
      decisions.emplace_back(atn.getDecisionState(i), i);
  }
};

// ANTLR's simulators reading an OwnDfa: the same lookups as theirs, without the lock
// (the edges are only ever added to, by this simulator).
class OwnLexerSimulator : public antlr4::atn::LexerATNSimulator {
 public:
  OwnLexerSimulator(antlr4::Lexer* lexer, OwnDfa& dfa)
      : LexerATNSimulator(lexer, lexer->getATN(), dfa.decisions, dfa.contexts) {}

 protected:
  antlr4::dfa::DFAState* getExistingTargetState(antlr4::dfa::DFAState* s, size_t t) override {
    if (t > MAX_DFA_EDGE) return nullptr;
    auto edge = s->edges.find(t - MIN_DFA_EDGE);
    return edge == s->edges.end() ? nullptr : edge->second;
  }
};

class OwnParserSimulator : public antlr4::atn::ParserATNSimulator {
 public:
  OwnParserSimulator(antlr4::Parser* parser, OwnDfa& dfa)
      : ParserATNSimulator(parser, parser->getATN(), dfa.decisions, dfa.contexts) {}

 protected:
  antlr4::dfa::DFAState* getExistingTargetState(antlr4::dfa::DFAState* previous,
                                                size_t t) override {
    auto edge = previous->edges.find(t);
    return edge == previous->edges.end() ? nullptr : edge->second;
  }
};

// The generated lexer on an OwnDfa.
class OwnDfaLexer : public CtlLexer {
 public:
  explicit OwnDfaLexer(antlr4::CharStream* in) : CtlLexer(in), dfa_(getATN()) {
    delete _interpreter;  // the generated one, on the shared DFA
    _interpreter = new OwnLexerSimulator(this, dfa_);
  }
  ~OwnDfaLexer() override {
    delete _interpreter;  // before dfa_ goes
    _interpreter = nullptr;
  }

 private:
  OwnDfa dfa_;
};

class GuardedParser : public CtlParser {
 public:
  // `dfa`: the parse's own prediction cache, made by the first of its parsers (null:
  // the generated, shared one).
  GuardedParser(antlr4::TokenStream* in, int maxDepth, std::optional<OwnDfa>* dfa = nullptr)
      : CtlParser(in), maxDepth_(maxDepth) {
    if (dfa) {
      if (!*dfa) dfa->emplace(getATN());
      delete _interpreter;  // the generated one, on the shared DFA
      _interpreter = new OwnParserSimulator(this, **dfa);
      own_ = true;
    }
  }
  ~GuardedParser() override {
    if (own_) {
      delete _interpreter;
      _interpreter = nullptr;
    }
  }

  using CtlParser::enterRecursionRule;
  void enterRule(antlr4::ParserRuleContext* ctx, size_t state, size_t rule) override {
    guard(ctx);
    CtlParser::enterRule(ctx, state, rule);
  }
  void enterRecursionRule(antlr4::ParserRuleContext* ctx, size_t state, size_t rule,
                          int precedence) override {
    guard(ctx);
    CtlParser::enterRecursionRule(ctx, state, rule, precedence);
  }

 private:
  // A new context's parents are exactly the rules being run (left-recursive csg
  // contexts are re-parented onto the invoker), so this walk is the stack depth.
  void guard(antlr4::ParserRuleContext* ctx) {
    if (ctx->depth() > maxDepth_) throw TooDeep{};
  }
  int maxDepth_;
  bool own_ = false;
};

// The CSG entry's strategy: the first syntax error ends the parse, at its token
// (reportCsgError words it); no recovery, the expression is a line or two.
class FirstError : public antlr4::DefaultErrorStrategy {
 public:
  struct Found {
    size_t index;  // the offending token's: a word's index, or the count for the end
  };

  void reportError(antlr4::Parser*, const antlr4::RecognitionException& e) override {
    throw Found{e.getOffendingToken() ? e.getOffendingToken()->getTokenIndex() : 0};
  }

 protected:
  void reportUnwantedToken(antlr4::Parser* p) override {
    throw Found{p->getCurrentToken()->getTokenIndex()};
  }
  void reportMissingToken(antlr4::Parser* p) override {
    throw Found{p->getCurrentToken()->getTokenIndex()};
  }
};

// A CSG expression's syntax error at word `at` (words.size(): the end), told by what
// was expected there: a primitive (after an operator or '(') or an operator.
void reportCsgError(const std::vector<CsgWord>& w, size_t at, std::string_view what,
                    Diagnostics& diags) {
  auto isOperator = [](const std::string& s) { return s == "*" || s == "+" || s == "-"; };
  at = std::min(at, w.size());
  std::vector<size_t> open;  // the '(' open before `at`, innermost last
  for (size_t i = 0; i < at; ++i)
    if (w[i].text == "(")
      open.push_back(i);
    else if (w[i].text == ")" && !open.empty())
      open.pop_back();
  const bool end = at == w.size();
  const bool operandNext = at == 0 || isOperator(w[at - 1].text) || w[at - 1].text == "(";
  DiagCode code = DiagCode::BadExpression;
  if (operandNext && end)
    diags.error(
        w[at - 1].range,
        fmt::format("{} ends with '{}': a primitive is missing after it", what, w[at - 1].text),
        code);
  else if (operandNext)
    diags.error(w[at].range, fmt::format("expected a primitive before '{}'", w[at].text), code);
  else if (!open.empty() && (end || w[at].text != ")"))
    diags.error(w[open.back()].range, "this '(' is not closed", code);
  else if (end)
    diags.error(w.back().range, fmt::format("{} is not complete", what), code);
  else if (w[at].text == ")")
    diags.error(w[at].range, "this ')' closes nothing", code);
  else
    diags.error(w[at].range,
                fmt::format("expected an operator (*, - or +) before '{}'", w[at].text), code);
}

// The token types of the grammar's literals, looked up by spelling once per parse
// (the generated constants are numbered in the order the grammar mentions them).
struct Literals {
  size_t braceOpen = 0, braceClose = 0, parenOpen = 0, parenClose = 0, semicolon = 0, display = 0,
         star = 0, plus = 0, minus = 0;

  explicit Literals(const antlr4::dfa::Vocabulary& v) {
    for (size_t t = 1; t <= v.getMaxTokenType(); ++t) {
      const std::string n = v.getLiteralName(t);
      size_t* slot = n == "'{'"         ? &braceOpen
                     : n == "'}'"       ? &braceClose
                     : n == "'('"       ? &parenOpen
                     : n == "')'"       ? &parenClose
                     : n == "';'"       ? &semicolon
                     : n == "'display'" ? &display
                     : n == "'*'"       ? &star
                     : n == "'+'"       ? &plus
                     : n == "'-'"       ? &minus
                                        : nullptr;
      if (slot) *slot = t;
    }
  }
  bool opens(size_t t) const { return t == braceOpen || t == parenOpen; }
  bool closes(size_t t) const { return t == braceClose || t == parenClose; }
};

// A construct the builder does not know: the grammar has an alternative that this
// file does not build. Never from a script (every alternative is built below); it
// becomes an "internal error" diagnostic at the construct, not a silent 0.
struct Unbuilt {
  antlr4::ParserRuleContext* at;
  const char* what;
};

[[noreturn]] void unreachable(antlr4::ParserRuleContext* at, const char* what) {
  throw Unbuilt{at, what};
}

template <class T>
T* need(T* part, antlr4::ParserRuleContext* at, const char* what) {
  if (!part) unreachable(at, what);
  return part;
}

// The parse tree's nodes told apart by their exact type, where the generated accessors
// (`ctx->value()`, `ctx->NUMBER()`) and chains of dynamic_cast were a sixth of a large
// script's parse: every generated context class is a leaf of its hierarchy (a labelled
// alternative's, or a rule's without labels), and a token is a TerminalNodeImpl (or its
// ErrorNodeImpl), so typeid names it.
template <class T>
T* exactly(antlr4::tree::ParseTree* t) {
  return t && typeid(*t) == typeid(T) ? static_cast<T*>(t) : nullptr;
}

// A child's rule context (of rule `rule`), or null for a token (or another rule).
antlr4::ParserRuleContext* asRule(antlr4::tree::ParseTree* t, size_t rule) {
  const std::type_info& type = typeid(*t);
  if (type == typeid(antlr4::tree::TerminalNodeImpl) || type == typeid(antlr4::tree::ErrorNodeImpl))
    return nullptr;
  auto* r = static_cast<antlr4::ParserRuleContext*>(t);  // the only other kind of node
  return r->getRuleIndex() == rule ? r : nullptr;
}

// The i-th child of rule `rule`, as the generated `ctx->number(i)` finds it.
template <class T>
T* ruleChild(antlr4::ParserRuleContext* ctx, size_t rule, size_t i = 0) {
  for (antlr4::tree::ParseTree* c : ctx->children)
    if (auto* r = asRule(c, rule); r && i-- == 0) return static_cast<T*>(r);
  return nullptr;
}

// A rule's first or last token when it is of `type`: the NUMBER of `'-'? NUMBER`, the
// two of `NUMBER ':' NUMBER` (a token's node is reached only through a dynamic_cast:
// TerminalNodeImpl derives from ParseTree virtually).
Token* tokenOfType(Token* t, size_t type) {
  return t && t->getType() == type ? t : nullptr;
}

// Parse tree -> AST, with typed methods (no std::any visitors). A file is built one
// window of statements at a time (see parse()); comments are attached as each window
// is built, their state carried from one window to the next.
class Builder {
 public:
  Builder(const SourceFile& f, Diagnostics& d, size_t semicolon)
      : file_(f), diags_(d), semicolon_(semicolon) {}

  // The statements of one window, appended to `out`; `fileEnd`: the window ends at
  // the end of the file, so comments before its end close the file.
  void add(ast::File& out, CtlParser::ProgramContext* ctx, antlr4::BufferedTokenStream& tokens,
           bool fileEnd) {
    append(out, statements(ctx), tokens, fileEnd);
  }

  // A window's statements, built apart from the file (on any thread: the builder's own
  // state is only the comments', which `append` reads in the file's order).
  std::vector<ast::Stmt> statements(CtlParser::ProgramContext* ctx) {
    std::vector<ast::Stmt> stmts;
    for (antlr4::tree::ParseTree* c : ctx->children)
      if (auto* top = asRule(c, CtlParser::RuleTopStmt))
        if (auto* st = ruleChild<CtlParser::StmtContext>(top, CtlParser::RuleStmt))
          stmts.push_back(stmt(st));
    return stmts;
  }

  // A window's built statements, appended to `out`, with the window's comments.
  void append(ast::File& out, std::vector<ast::Stmt> stmts, antlr4::BufferedTokenStream& tokens,
              bool fileEnd) {
    const size_t first = out.stmts.size();
    out.stmts.insert(out.stmts.end(), std::make_move_iterator(stmts.begin()),
                     std::make_move_iterator(stmts.end()));
    attachComments(out, first, tokens, fileEnd);
  }

  // After the last window.
  void finish(ast::File& out) {
    trimFirst(out.stmts);
    trimBlanks(out.trailingComments, !out.stmts.empty());
  }

  std::unique_ptr<ast::Csg> csg(CtlParser::CsgContext* ctx) {
    auto c = std::make_unique<ast::Csg>();
    c->range = range(ctx);
    using Csg = CtlParser::CsgContext;
    const size_t rule = CtlParser::RuleCsg;
    if (auto* l = exactly<CtlParser::CsgLeafContext>(ctx)) {
      c->name = need(ruleChild<CtlParser::WordContext>(l, CtlParser::RuleWord), ctx,
                     "a CSG leaf without its word")
                    ->getStart()
                    ->getText();
    } else if (auto* p = exactly<CtlParser::CsgParenContext>(ctx)) {
      c = csg(need(ruleChild<Csg>(p, rule), ctx, "parentheses without an expression"));
      c->parenthesized = true;
    } else if (auto* i = exactly<CtlParser::CsgIntersectContext>(ctx)) {
      c->op = ast::Csg::Op::Intersection;
      c->left = csg(need(ruleChild<Csg>(i, rule, 0), ctx, "'*' without its left side"));
      c->right = csg(need(ruleChild<Csg>(i, rule, 1), ctx, "'*' without its right side"));
    } else if (auto* u = exactly<CtlParser::CsgUnionOrDiffContext>(ctx)) {
      const std::string op = need(u->op, ctx, "a CSG operator")->getText();
      c->op = op == "+"   ? ast::Csg::Op::Union
              : op == "-" ? ast::Csg::Op::Difference
                          : (unreachable(ctx, "a CSG operator other than '+' and '-'"), c->op);
      c->left = csg(need(ruleChild<Csg>(u, rule, 0), ctx, "an operator without its left side"));
      c->right = csg(need(ruleChild<Csg>(u, rule, 1), ctx, "an operator without its right side"));
    } else {
      unreachable(ctx, "a CSG alternative");
    }
    return c;
  }

 private:
  SourceRange range(antlr4::ParserRuleContext* ctx) {
    SourceRange a = tokenRange(file_, ctx->getStart());
    SourceRange b = tokenRange(file_, ctx->getStop());
    if (ctx->getStop() && ctx->getStart() &&
        ctx->getStop()->getTokenIndex() < ctx->getStart()->getTokenIndex())
      return a;  // empty rule
    return SourceRange::span(a, b);
  }

  ast::Value wordValue(CtlParser::WordContext* w) {
    ast::Value v;
    v.kind = ast::Value::Kind::Word;
    v.text = w->getStart()->getText();
    v.range = range(w);
    return v;
  }

  ast::Stmt stmt(CtlParser::StmtContext* ctx) {
    ast::Stmt s;
    s.range = range(ctx);
    if (auto* d = exactly<CtlParser::DisplayStmtContext>(ctx)) {
      s.head = "display";
      s.headRange = tokenRange(file_, d->getStart());
      // In the grammar's order: the expression, then its material's word and values.
      s.csg = csg(need(ruleChild<CtlParser::CsgContext>(d, CtlParser::RuleCsg), ctx,
                       "a display without its expression"));
      for (antlr4::tree::ParseTree* c : d->children)
        if (auto* w = asRule(c, CtlParser::RuleWord))
          s.values.push_back(wordValue(static_cast<CtlParser::WordContext*>(w)));
        else if (auto* v = asRule(c, CtlParser::RuleValue))
          s.values.push_back(value(static_cast<CtlParser::ValueContext*>(v)));
    } else if (auto* p = exactly<CtlParser::PlainStmtContext>(ctx)) {
      auto* head = need(ruleChild<CtlParser::WordContext>(p, CtlParser::RuleWord), ctx,
                        "a statement without its word");
      s.head = head->getStart()->getText();
      s.headRange = range(head);
      for (antlr4::tree::ParseTree* c : p->children) {
        if (auto* b = asRule(c, CtlParser::RuleBinding)) {
          s.binding = need(ruleChild<CtlParser::WordContext>(b, CtlParser::RuleWord), ctx,
                           "a binding without its name")
                          ->getText();
          s.bindingRange = range(b);
          s.equalsRange = tokenRange(file_, need(p->eq, ctx, "a binding without its '='"));
        } else if (auto* v = asRule(c, CtlParser::RuleValue)) {
          s.values.push_back(value(static_cast<CtlParser::ValueContext*>(v)));
        } else if (auto* k = asRule(c, CtlParser::RuleBlock)) {
          s.block = block(static_cast<CtlParser::BlockContext*>(k));
        }
      }
    } else {
      unreachable(ctx, "a statement alternative");
    }
    s.firstToken = ctx->getStart()->getTokenIndex();
    s.lastToken = ctx->getStop() ? ctx->getStop()->getTokenIndex() : s.firstToken;
    return s;
  }

  std::unique_ptr<ast::Block> block(CtlParser::BlockContext* ctx) {
    auto b = std::make_unique<ast::Block>();
    b->open = tokenRange(file_, ctx->getStart());
    b->close = tokenRange(file_, ctx->getStop());
    b->inlineLayout = ctx->getStart()->getLine() == ctx->getStop()->getLine();
    b->openToken = ctx->getStart()->getTokenIndex();
    b->closeToken = ctx->getStop()->getTokenIndex();
    for (antlr4::tree::ParseTree* c : ctx->children)
      if (auto* s = asRule(c, CtlParser::RuleStmt))
        b->stmts.push_back(stmt(static_cast<CtlParser::StmtContext*>(s)));
    return b;
  }

  double parseNumber(const std::string& text, const SourceRange& r, bool negative) {
    errno = 0;
    double v = std::strtod(text.c_str(), nullptr);
    // Quote the number as written (with its sign), but not 10,000 digits of it.
    std::string shown =
        (negative ? "-" : "") + (text.size() > 24 ? text.substr(0, 20) + "..." : text);
    if (errno == ERANGE && std::isinf(v)) {
      diags_.error(r, fmt::format("number {} is too large", shown), DiagCode::NumberRange);
      v = 0;
    } else if (errno == ERANGE && v == 0) {
      diags_.warning(r, fmt::format("number {} is too small to represent and becomes 0", shown),
                     DiagCode::NumberUnderflow);
    } else if (!std::isfinite(v)) {
      diags_.error(r, fmt::format("number {} is not finite", shown), DiagCode::NumberRange);
      v = 0;
    }
    return negative ? -v : v;
  }

  double number(CtlParser::NumberContext* ctx, std::string* text) {
    bool neg = ctx->children.size() > 1;
    std::string t =
        need(tokenOfType(ctx->getStop(), CtlLexer::NUMBER), ctx, "a number without its digits")
            ->getText();
    if (text) *text = (neg ? "-" : "") + t;
    return parseNumber(t, range(ctx), neg);
  }

  ast::Value value(CtlParser::ValueContext* ctx) {
    using K = ast::Value::Kind;
    ast::Value v;
    v.range = range(ctx);
    using Number = CtlParser::NumberContext;
    const size_t num = CtlParser::RuleNumber;
    // The commonest alternatives first: each test is a comparison of types.
    if (auto* vec = exactly<CtlParser::VectorValueContext>(ctx)) {
      v.kind = K::Vector;
      for (antlr4::tree::ParseTree* c : vec->children)
        if (auto* n = asRule(c, num)) {
          std::string t;
          v.items.push_back(number(static_cast<Number*>(n), &t));
          v.itemTexts.push_back(t);
        }
    } else if (auto* n = exactly<CtlParser::NumberValueContext>(ctx)) {
      v.kind = K::Number;
      v.number = number(need(ruleChild<Number>(n, num), ctx, "a number value without its number"),
                        &v.text);
    } else if (auto* w = exactly<CtlParser::WordValueContext>(ctx)) {
      v.kind = K::Word;
      v.text = need(ruleChild<CtlParser::WordContext>(w, CtlParser::RuleWord), ctx,
                    "a word value without its word")
                   ->getStart()
                   ->getText();
    } else if (auto* p = exactly<CtlParser::PercentValueContext>(ctx)) {
      v.kind = K::Percent;
      v.number =
          number(need(ruleChild<Number>(p, num), ctx, "a percentage without its number"), &v.text);
    } else if (auto* s = exactly<CtlParser::StringValueContext>(ctx)) {
      v.kind = K::String;
      v.text = unescape(
          need(tokenOfType(s->getStart(), CtlLexer::STRING), ctx, "a string without its text")
              ->getText(),
          v.range);
    } else if (auto* r = exactly<CtlParser::RangeValueContext>(ctx)) {
      v.kind = K::Range;
      v.number =
          number(need(ruleChild<Number>(r, num, 0), ctx, "a range without its start"), &v.text);
      v.second =
          number(need(ruleChild<Number>(r, num, 1), ctx, "a range without its end"), &v.secondText);
    } else if (auto* q = exactly<CtlParser::RatioValueContext>(ctx)) {
      v.kind = K::Ratio;
      v.text = need(tokenOfType(q->getStart(), CtlLexer::NUMBER), ctx,
                    "a ratio without its first number")
                   ->getText();
      v.number = parseNumber(v.text, v.range, false);
      v.secondText = need(tokenOfType(q->getStop(), CtlLexer::NUMBER), ctx,
                          "a ratio without its second number")
                         ->getText();
      v.second = parseNumber(v.secondText, v.range, false);
    } else if (exactly<CtlParser::ArrowValueContext>(ctx)) {
      v.kind = K::Arrow;
      v.text = "->";
    } else {
      unreachable(ctx, "a value alternative");
    }
    return v;
  }

  std::string unescape(const std::string& quoted, const SourceRange& r) {
    std::string out;
    for (size_t i = 1; i + 1 < quoted.size(); ++i) {
      char c = quoted[i];
      if (c != '\\') {
        out += c;
        continue;
      }
      char e = quoted[++i];
      switch (e) {
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case '\\':
          out += '\\';
          break;
        case '"':
          out += '"';
          break;
        default: {
          // The escaped character whole: it may be several UTF-8 bytes.
          const size_t len = base::utf8Next(quoted, i) - i;
          diags_.error(r,
                       fmt::format("unknown escape '\\{}' in string (use \\\\, \\\", \\n or \\t)",
                                   quoted.substr(i, len)),
                       DiagCode::StringEscape);
          i += len - 1;
        }
      }
    }
    return out;
  }

  void index(std::vector<ast::Stmt>& stmts, size_t from) {
    for (size_t k = from; k < stmts.size(); ++k) {
      ast::Stmt& s = stmts[k];
      byStart_[s.firstToken] = &s;
      byStop_[s.lastToken] = &s;
      if (s.block) {
        byOpen_[s.block->openToken] = s.block.get();
        byClose_[s.block->closeToken] = s.block.get();
        index(s.block->stmts, 0);
      }
    }
  }

  // Comments closing a block or the file: no blank line before the '}' or the end,
  // nor after the '{' or the file's start; one after the last statement is kept.
  static void trimBlanks(std::vector<std::string>& v, bool afterStmts) {
    while (!afterStmts && !v.empty() && v.front().empty()) v.erase(v.begin());
    while (!v.empty() && v.back().empty()) v.pop_back();
  }

  static void trimFirst(std::vector<ast::Stmt>& stmts) {
    if (!stmts.empty()) {
      auto& lc = stmts.front().leadingComments;
      while (!lc.empty() && lc.front().empty()) lc.erase(lc.begin());
    }
    for (auto& s : stmts)
      if (s.block) {
        trimBlanks(s.block->closingComments, !s.block->stmts.empty());
        trimFirst(s.block->stmts);
      }
  }

  // Comments are on the hidden channel; each goes to the statement, block or file
  // whose layout it belongs to, so that `ctl fmt` keeps it. Blank lines between
  // statements are kept as "" entries (runs collapse to one). A window ends after a
  // line's end, so a comment and the tokens before it on its line are in one window;
  // comments above a statement may be in the window before (kept in buffer_).
  void attachComments(ast::File& file, size_t first, antlr4::BufferedTokenStream& tokens,
                      bool fileEnd) {
    byStart_.clear();
    byStop_.clear();
    byOpen_.clear();
    byClose_.clear();
    index(file.stmts, first);
    for (size_t i = 0; i < tokens.size(); ++i) {
      Token* t = tokens.get(i);
      size_t type = t->getType();
      int line = int(t->getLine());
      if (type == CtlLexer::LINE_COMMENT) {
        std::string text = t->getText();
        while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
          text.pop_back();
        Token* prev = nullptr;  // a significant token before it on its line
        for (size_t k = i; k-- > 0;) {
          Token* p = tokens.get(k);
          if (int(p->getLine()) != line || p->getType() == CtlLexer::NL) break;
          if (p->getChannel() == Token::DEFAULT_CHANNEL && p->getType() != semicolon_) {
            prev = p;
            break;
          }
        }
        if (prev) {
          size_t pi = prev->getTokenIndex();
          if (auto o = byOpen_.find(pi); o != byOpen_.end()) {
            o->second->openComment = text;
          } else if (auto st = byStop_.find(pi); st != byStop_.end()) {
            st->second->trailingComment = text;
          } else {
            buffer_.push_back(text);  // inside a statement broken by an error
          }
        } else {
          if (lastLine_ && line > lastLine_ + 1) buffer_.push_back("");
          buffer_.push_back(text);
        }
        lastLine_ = line;
        continue;
      }
      if (t->getChannel() != Token::DEFAULT_CHANNEL || type == CtlLexer::NL || type == semicolon_)
        continue;
      if (type == Token::EOF && !fileEnd) continue;  // the window's end, not the file's
      if (lastLine_ && line > lastLine_ + 1) buffer_.push_back("");
      if (auto st = byStart_.find(i); st != byStart_.end()) {
        st->second->leadingComments = std::move(buffer_);
      } else if (auto cl = byClose_.find(i); cl != byClose_.end()) {
        cl->second->closingComments = std::move(buffer_);
      } else if (type == Token::EOF) {
        file.trailingComments = std::move(buffer_);
      }
      buffer_.clear();
      lastLine_ = line;
    }
  }

  const SourceFile& file_;
  Diagnostics& diags_;
  size_t semicolon_;                                         // the token type of ';'
  std::unordered_map<size_t, ast::Stmt*> byStart_, byStop_;  // token index in the window
  std::unordered_map<size_t, ast::Block*> byOpen_, byClose_;
  std::vector<std::string> buffer_;  // comments waiting for the statement they are above
  int lastLine_ = 0;                 // last line that held a significant token or a comment
};

// Where a window of the file starts: its first token's index in the whole file (every
// token the lexer makes counts, comments too) and its line.
struct WindowStart {
  size_t token = 0;
  size_t line = 1;
};

// A token as the pre-scan's lexer made it, kept so that the parse does not lex the file
// a second time (that was a third of a large script's parse): 20 bytes where an ANTLR
// token is over 100, so all of a file's fit where its parse tree would not.
struct Lexeme {
  uint32_t offset = 0;  // its first byte in the file
  uint32_t length = 0;  // bytes
  uint32_t line = 1;
  uint32_t col = 0;  // code points before it on its line (ANTLR's charPositionInLine)
  uint16_t type = 0;
};

// The pre-scan's tokens, in blocks that never move: the parse reads a window's tokens
// on other threads while the pre-scan adds the next windows' (WindowFeed). The table of
// blocks is made whole at the start (a token is at least a byte), so adding a token
// never moves what another thread reads.
class LexemeStore {
 public:
  explicit LexemeStore(size_t maxTokens) : blocks_(maxTokens / kBlock + 1) {}
  void push_back(const Lexeme& l) {
    auto& block = blocks_[size_ / kBlock];
    if (!block) block = std::make_unique<Lexeme[]>(kBlock);
    block[size_ % kBlock] = l;
    ++size_;
  }
  const Lexeme& operator[](size_t i) const { return blocks_[i / kBlock][i % kBlock]; }
  size_t size() const { return size_; }  // only by the pre-scan, or after it ended

 private:
  static constexpr size_t kBlock = 1 << 16;
  std::vector<std::unique_ptr<Lexeme[]>> blocks_;
  size_t size_ = 0;
};

// The first pass over the file's tokens: what can be told before parsing, the tokens,
// and where the parse may be cut into windows.
struct Scan {
  explicit Scan(const SourceFile& file) : lexemes(file.text.size() + 1) {
    // As many windows as there can be (each holds at least kWindowTokens tokens, but
    // the last), so that a new one never moves those another thread reads.
    starts.reserve(file.text.size() / 4096 + 2);
  }
  bool stop = false;  // a diagnostic that ends the file's parse (bad character, too deep)
  std::vector<size_t> unmatched;    // closers with nothing open, reported (file token indices)
  std::vector<WindowStart> starts;  // the windows; the last one ends at the end of file
  size_t tokens = 0;                // tokens before the end of file
  LexemeStore lexemes;              // every token before the end of file
  Lexeme eof;                       // the end of file's place
};

// The windows, handed from the pre-scan (on a thread of its own, for a large file) to
// the parse as they are cut: a window is complete once the next has started, or the
// scan has ended. The mutex orders the pre-scan's writes before the parse's reads.
class WindowFeed {
 public:
  void started(size_t windows) {  // windows [0, windows - 1) are complete
    {
      std::lock_guard<std::mutex> lock(m_);
      complete_ = windows - 1;
    }
    cv_.notify_all();
  }
  void ended() {
    {
      std::lock_guard<std::mutex> lock(m_);
      ended_ = true;
    }
    cv_.notify_all();
  }
  // Waits for window w: whether it exists, and whether it is the file's last.
  struct Ready {
    bool exists = false, last = false;
  };
  Ready wait(size_t w, const Scan& scan) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return ended_ || complete_ > w; });
    if (complete_ > w) return {true, false};
    return {w < scan.starts.size() && !scan.stop, w + 1 == scan.starts.size()};
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  size_t complete_ = 0;
  bool ended_ = false;
};

// The text from line `from` to the start of line `to` (past the last line: the end).
std::string_view lines(const SourceFile& file, size_t from, size_t to) {
  const size_t begin = file.lineStarts[from - 1];
  const size_t end = to <= file.lineStarts.size() ? file.lineStarts[to - 1] : file.text.size();
  return std::string_view(file.text).substr(begin, end - begin);
}

// ANTLR's input stream, loaded without its UTF-8 converter: `load` goes through
// std::wstring_convert and a fresh UTF-32 string each time, which was a sixth of a
// large script's parse, most of it page faults (perf, bench/bench_check). The text is
// already checked (checkUtf8), and the buffer is kept from one piece to the next.
class Utf8Input : public antlr4::ANTLRInputStream {
 public:
  void loadText(std::string_view text) {
    _data.resize(text.size());  // never more code points than bytes
    size_t n = 0;
    for (size_t i = 0; i < text.size();) {
      const auto c = static_cast<unsigned char>(text[i]);
      const size_t len = c < 0x80 ? 1 : c < 0xe0 ? 2 : c < 0xf0 ? 3 : 4;
      char32_t cp = len == 1 ? c : len == 2 ? c & 0x1f : len == 3 ? c & 0x0f : c & 0x07;
      for (size_t k = 1; k < len && i + k < text.size(); ++k)
        cp = (cp << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3f);
      _data[n++] = cp;
      i += len;
    }
    _data.resize(n);
    p = 0;
  }
};

// The lexer reads `text`, which starts at the start of line `line`. ANTLR's input
// stream holds its text as UTF-32: one for a piece, never for the file.
void lexFrom(antlr4::Lexer& lexer, Utf8Input& input, std::string_view text, size_t line) {
  input.loadText(text);
  lexer.setInputStream(&input);
  lexer.setLine(line);
  lexer.setCharPositionInLine(0);
}

// The pre-scan's tokens of windows [from, to) as ANTLR tokens, made one at a time as
// the parser asks for them, then an end of file: the file's, or at the next window's
// first token where the window was cut.
class StoredTokens : public antlr4::TokenSource {
 public:
  // Tokens [first, end); then the end of file, or (`fileEnd` false) the token at `end`,
  // the next window's first, as the end of this one.
  StoredTokens(const SourceFile& file, const Scan& scan, size_t first, size_t end, bool fileEnd)
      : file_(file), scan_(scan), next_(first), end_(end), fileEnd_(fileEnd) {}
  // Windows [from, to) of a scan that has ended.
  static std::unique_ptr<StoredTokens> windows(const SourceFile& file, const Scan& scan,
                                               size_t from, size_t to) {
    const bool fileEnd = to >= scan.starts.size();
    return std::make_unique<StoredTokens>(file, scan, scan.starts[from].token,
                                          fileEnd ? scan.tokens : scan.starts[to].token, fileEnd);
  }

  std::unique_ptr<Token> nextToken() override {
    const bool atEnd = next_ >= end_;
    const Lexeme& l = here();
    if (!atEnd) ++next_;
    const size_t type = atEnd ? size_t(Token::EOF) : l.type;
    const size_t channel =
        type == CtlLexer::LINE_COMMENT ? Token::HIDDEN_CHANNEL : Token::DEFAULT_CHANNEL;
    std::string text = atEnd ? "<EOF>" : file_.text.substr(l.offset, l.length);
    // Character indices: only their difference (a token's length in code points, for
    // its range) is read; the lexer's would count from its piece's start.
    size_t points = 0;
    if (!atEnd)
      for (char c : text) points += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
    auto t = std::make_unique<antlr4::CommonToken>(std::make_pair(this, nullptr), type, channel,
                                                   l.offset, l.offset + points - 1);
    t->setLine(l.line);
    t->setCharPositionInLine(l.col);
    t->setText(std::move(text));
    return t;
  }
  size_t getLine() const override { return here().line; }
  size_t getCharPositionInLine() override { return here().col; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return file_.path; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override {
    return antlr4::CommonTokenFactory::DEFAULT.get();
  }

 private:
  const Lexeme& here() const {
    if (next_ < end_) return scan_.lexemes[next_];
    return fileEnd_ ? scan_.eof : scan_.lexemes[end_];
  }

  const SourceFile& file_;
  const Scan& scan_;
  size_t next_, end_;
  bool fileEnd_;
};

// Windows hold at least this many tokens (the parser is set up once per window), and
// end after a line's end outside any bracket.
constexpr size_t kWindowTokens = 4096;
// A line this long (a tool's output: statements joined by ';') is cut after a ';'
// outside any bracket, so that its parse tree does not live whole either; not before
// a comment, which belongs to the statement before it.
constexpr size_t kLineWindowTokens = 4 * kWindowTokens;
// A window with a syntax error is parsed again, with the diagnostic error strategy,
// together with the windows after it up to this many tokens: error recovery then reads
// on as it would over the whole file, while memory stays bounded.
constexpr size_t kErrorWindowTokens = 1 << 16;

// From this size on, the pre-scan runs on a thread of its own beside the parse of the
// windows it has cut (below it, one window or a few: not worth a thread).
constexpr size_t kOverlapBytes = 256 << 10;

// Bad characters, unmatched closers, nesting and display terms, checked on the token
// types as the lexer makes them (none is kept); and the window starts.
void prescan(OwnDfaLexer& lexer, Utf8Input& input, const Literals& lit, const SourceFile& file,
             Diagnostics& diags, const ParseLimits& limits, Scan& scan, WindowFeed& feed) {
  struct EndFeed {  // however the scan ends
    WindowFeed& feed;
    ~EndFeed() { feed.ended(); }
  } endFeed{feed};
  scan.starts.push_back({});
  bool fatal = false;
  int depth = 0;
  std::vector<size_t> open;  // the brackets open at this point, innermost last
  size_t csgTerms = 0;
  bool inDisplay = false;
  bool cut = false;      // the next token starts a window
  bool semiCut = false;  // the next token starts one, unless it is a comment or a separator
  size_t i = 0;
  size_t lastType = 0, lastStop = 0;  // the token before, for "m/s2"
  // The text is read in pieces of whole lines (a token never spans a line's end).
  constexpr size_t kPieceBytes = 1 << 20;
  size_t pieceLine = 1;
  // Where the lexer's code point indices (from the piece's start) are in the file's
  // bytes: the same but for the piece's start, unless the piece has other than ASCII.
  size_t pieceByte = 0, cursorPoint = 0, cursorByte = 0;
  bool pieceAscii = true;
  auto nextPiece = [&]() -> bool {
    if (pieceLine > size_t(file.lineCount())) return false;
    size_t to = pieceLine + 1;
    while (to <= size_t(file.lineCount()) &&
           file.lineStarts[to - 1] - file.lineStarts[pieceLine - 1] < kPieceBytes)
      ++to;
    std::string_view text = lines(file, pieceLine, to);
    pieceByte = file.lineStarts[pieceLine - 1];
    // As ANTLRInputStream::load: a byte-order mark at the file's start is not text.
    if (pieceLine == 1 && text.substr(0, 3) == "\xef\xbb\xbf") {
      text.remove_prefix(3);
      pieceByte += 3;
    }
    lexFrom(lexer, input, text, pieceLine);
    pieceAscii = input.size() == text.size();
    cursorPoint = 0;
    cursorByte = pieceByte;
    pieceLine = to;
    return true;
  };
  auto byteAt = [&](size_t point) {
    if (pieceAscii) return pieceByte + point;
    for (; cursorPoint < point; ++cursorPoint)
      cursorByte += utf8SequenceLength(file.text, cursorByte);
    return cursorByte;
  };
  nextPiece();
  for (;; ++i) {
    std::unique_ptr<Token> t = lexer.nextToken();
    const size_t type = t->getType();
    if (type == Token::EOF) {
      if (nextPiece()) {
        --i;
        continue;
      }
      scan.eof.offset = uint32_t(file.text.size());
      scan.eof.line = uint32_t(t->getLine());
      scan.eof.col = uint32_t(t->getCharPositionInLine());
      scan.eof.type = 0;
      break;
    }
    {
      Lexeme l;
      l.offset = uint32_t(byteAt(t->getStartIndex()));
      l.length = uint32_t(byteAt(t->getStopIndex() + 1) - l.offset);
      l.line = uint32_t(t->getLine());
      l.col = uint32_t(t->getCharPositionInLine());
      l.type = uint16_t(type);
      scan.lexemes.push_back(l);
    }
    if (semiCut) {
      cut = type != CtlLexer::LINE_COMMENT && type != CtlLexer::NL && type != lit.semicolon;
      semiCut = false;
    }
    if (cut) {
      scan.starts.push_back({i, t->getLine()});
      feed.started(scan.starts.size());
      cut = false;
    }
    const size_t prevType = lastType, prevStop = lastStop;
    lastType = type;
    lastStop = t->getStopIndex();
    if (type == CtlLexer::BAD) {
      std::string text = t->getText();
      std::string what;
      if (text == "\"")
        what = "unterminated string (a string ends with '\"' on the same line)";
      else if (text == "/" && prevType == CtlLexer::IDENT && prevStop + 1 == t->getStartIndex())
        // `gravity 9.8 m/s2`: units are words.
        what =
            "unexpected '/': a unit is written in words, 'per s2' or 'per frame2' (as in "
            "'gravity 9.8 per s2'); comments start with '//'";
      else if (text == "/")
        what = "unexpected '/' (comments start with '//')";
      else if (static_cast<unsigned char>(text[0]) >= 0x80)
        what = fmt::format(
            "unexpected character '{}': names are ASCII letters, digits and '_' (other text "
            "goes in a \"string\")",
            text);
      else if (static_cast<unsigned char>(text[0]) < 0x20 || text[0] == 0x7f)
        what = fmt::format("unexpected control character U+{:04X}",
                           static_cast<unsigned char>(text[0]));
      else
        what = fmt::format("unexpected character '{}'", text);
      if (!fatal || !diags.tooManyErrors())
        diags.error(tokenRange(file, t.get()), what, DiagCode::BadCharacter);
      fatal = true;
      continue;
    }
    if (lit.opens(type)) {
      if (++depth > limits.maxNesting) {
        diags.error(tokenRange(file, t.get()),
                    fmt::format("nesting deeper than {} levels of '{{' and '('", limits.maxNesting),
                    DiagCode::TooDeep);
        scan.stop = true;
        return;
      }
      open.push_back(type);
    } else if (lit.closes(type)) {
      if (depth > 0) --depth;
      if (open.empty()) {
        scan.unmatched.push_back(i);
        if (!diags.tooManyErrors())
          diags.error(tokenRange(file, t.get()),
                      fmt::format("unmatched '{}': no '{}' is open here", t->getText(),
                                  type == lit.braceClose ? "{" : "("),
                      DiagCode::Syntax);
      } else {
        open.pop_back();
      }
    }
    if (type == lit.display) {
      inDisplay = true;
      csgTerms = 0;
    } else if (type == CtlLexer::NL || type == lit.semicolon) {
      inDisplay = false;
    } else if (inDisplay && type == CtlLexer::IDENT && ++csgTerms > limits.maxCsgTerms) {
      diags.error(tokenRange(file, t.get()),
                  fmt::format("display expression has more than {} terms", limits.maxCsgTerms),
                  DiagCode::TooDeep);
      scan.stop = true;
      return;
    }
    if (type == CtlLexer::NL && depth == 0 && i + 1 - scan.starts.back().token >= kWindowTokens)
      cut = true;
    else if (type == lit.semicolon && depth == 0 &&
             i + 1 - scan.starts.back().token >= kLineWindowTokens)
      semiCut = true;
  }
  scan.tokens = i;
  scan.stop = fatal;
}

// The first stage's parse of a window: SLL prediction, and the first syntax error ends
// it (no recovery, no message); the window is then parsed again with full LL and the
// error strategy that words the diagnostics.
void quickParse(GuardedParser& parser) {
  parser.removeErrorListeners();
  parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
      antlr4::atn::PredictionMode::SLL);
}

int parserDepth(const ParseLimits& limits) {
  // A bracket level costs at most three rules ('a + b * (' in a display expression).
  return 3 * std::max(limits.maxNesting, 0) + 16;
}

void reportTooDeep(const SourceFile& file, Diagnostics& diags, const ParseLimits& limits,
                   const Token* at) {
  diags.error(tokenRange(file, at),
              fmt::format("nesting deeper than {} levels of '{{' and '('", limits.maxNesting),
              DiagCode::TooDeep);
}

void reportUnbuilt(const SourceFile& file, Diagnostics& diags, const Unbuilt& u) {
  diags.error(tokenRange(file, u.at ? u.at->getStart() : nullptr),
              fmt::format("internal error: the parser read {} that the front end does not "
                          "build (compiler/syntax/parse.cpp and grammar/Ctl.g4 disagree)",
                          u.what),
              DiagCode::Internal);
}

// A window the first stage parsed and built on a thread of its own: its statements,
// its tokens (kept for the comments, attached in the file's order) and the builder's
// diagnostics (a number too large), made with the file's options.
struct QuickWindow {
  size_t window = 0;
  bool last = false;    // the file's last window
  bool parsed = false;  // false: a syntax error (or too deep); the second stage reports it
  std::unique_ptr<StoredTokens> source;
  std::unique_ptr<antlr4::CommonTokenStream> tokens;
  std::vector<ast::Stmt> stmts;
  std::unique_ptr<Diagnostics> diags;
  std::optional<Unbuilt> unbuilt;
};

// A window the feed says is complete: its tokens.
struct WindowSpan {
  size_t window = 0, first = 0, end = 0;
  bool last = false;
};

// The first stage over the file's windows, as the pre-scan cuts them: each window parsed
// with SLL prediction (its first syntax error ends it) and built on whichever thread is
// free, two windows a thread in flight, then handed to `take` in the file's order, so
// the tree and the diagnostics are the same whatever the thread count. Each thread has
// its own prediction cache (OwnDfa), as one parse has. Stops at the first window that
// does not parse, and returns it (or the number of windows the feed gave: every one
// parsed).
size_t quickWindows(const SourceFile& file, const Scan& scan, WindowFeed& feed, const Literals& lit,
                    const ParseLimits& limits, const DiagnosticOptions& options,
                    const std::function<void(QuickWindow&)>& take) {
  tbb::enumerable_thread_specific<std::optional<OwnDfa>> dfas;
  auto parseOne = [&](const WindowSpan& span) {
    auto q = std::make_shared<QuickWindow>();
    q->window = span.window;
    q->last = span.last;
    q->source = std::make_unique<StoredTokens>(file, scan, span.first, span.end, span.last);
    q->tokens = std::make_unique<antlr4::CommonTokenStream>(q->source.get());
    q->diags = std::make_unique<Diagnostics>(options);
    GuardedParser parser(q->tokens.get(), parserDepth(limits), &dfas.local());
    quickParse(parser);
    try {
      CtlParser::ProgramContext* tree = parser.program();
      q->parsed = true;
      Builder builder(file, *q->diags, lit.semicolon);
      q->stmts = builder.statements(tree);
    } catch (const antlr4::ParseCancellationException&) {
    } catch (const TooDeep&) {
      // Reported by the second stage, with the error strategy's recovery.
    } catch (const Unbuilt& u) {
      q->unbuilt = u;
    }
    return q;
  };
  constexpr size_t kNone = size_t(-1);
  size_t next = 0, firstUnparsed = kNone;
  std::atomic<bool> stop{false};
  const size_t inFlight = 2 * size_t(std::max(tbb::this_task_arena::max_concurrency(), 1));
  tbb::parallel_pipeline(
      inFlight, tbb::make_filter<void, WindowSpan>(
                    tbb::filter_mode::serial_in_order,
                    [&](tbb::flow_control& fc) -> WindowSpan {
                      const WindowFeed::Ready ready =
                          stop ? WindowFeed::Ready{} : feed.wait(next, scan);
                      if (!ready.exists) {
                        fc.stop();
                        return {};
                      }
                      // Read after the feed said so: the pre-scan has written these.
                      WindowSpan span{next, scan.starts[next].token, 0, ready.last};
                      span.end = ready.last ? scan.tokens : scan.starts[next + 1].token;
                      ++next;
                      return span;
                    }) &
                    tbb::make_filter<WindowSpan, std::shared_ptr<QuickWindow>>(
                        tbb::filter_mode::parallel,
                        [&](const WindowSpan& span) -> std::shared_ptr<QuickWindow> {
                          if (stop) return nullptr;  // past a window that did not parse
                          return parseOne(span);
                        }) &
                    tbb::make_filter<std::shared_ptr<QuickWindow>, void>(
                        tbb::filter_mode::serial_in_order, [&](std::shared_ptr<QuickWindow> q) {
                          if (!q || firstUnparsed != kNone) return;
                          if (!q->parsed) {
                            firstUnparsed = q->window;
                            stop = true;
                            return;
                          }
                          take(*q);
                        }));
  return firstUnparsed == kNone ? next : firstUnparsed;
}

}  // namespace
}  // namespace ctl

namespace ctl {

// Two passes over the file's tokens: the pre-scan (above), which lexes the file and
// keeps its tokens compactly, then the parse, one window of top-level statements at a
// time, so that neither ANTLR's tokens nor the parse tree of a large file ever live
// whole; only the compact tokens and the AST do.
ast::File parse(const SourceFile& file, Diagnostics& diags, const ParseLimits& limits) {
  ast::File empty;
  empty.source = &file;
  // Errors from this file only: diags may already hold another file's.
  const size_t errorsBefore = diags.errorCount();
  if (file.text.size() > limits.maxFileBytes) {
    diags.error(SourceRange{&file, 0, 0, 0, 0},
                fmt::format("file is {} bytes; the limit is {} bytes", file.text.size(),
                            limits.maxFileBytes),
                DiagCode::FileTooLarge);
    return empty;
  }
  if (!checkUtf8(file, diags)) return empty;

  Utf8Input input;  // a piece's text at a time
  OwnDfaLexer lexer(&input);
  // The pre-scan's diagnostics, its lexer's included, are its own while it runs beside
  // the parse, and come before the parse's, as they would from one pass after the other.
  Diagnostics scanned(diags.options());
  ErrorCollector scanCollector(file, scanned);
  lexer.removeErrorListeners();
  lexer.addErrorListener(&scanCollector);
  const Literals lit(lexer.getVocabulary());
  Scan scan(file);
  WindowFeed feed;
  ErrorCollector collector(file, diags);  // the second stage's parsers'

  ast::File out;
  out.source = &file;
  Builder builder(file, diags, lit.semicolon);
  size_t builderErrors = 0;  // a number too large: reported, the tree still returned
  auto parseErrors = [&] { return diags.errorCount() - errorsBefore - builderErrors; };
  bool reported = false;            // a syntax error of this file has been reported
  std::optional<OwnDfa> parserDfa;  // shared by the windows' parsers
  auto build = [&](CtlParser::ProgramContext* tree, antlr4::BufferedTokenStream& tokens,
                   bool fileEnd) {
    const size_t before = diags.errorCount();
    builder.add(out, tree, tokens, fileEnd);
    builderErrors += diags.errorCount() - before;
  };
  try {
    // The first stage, for a large file: the pre-scan on a thread of its own, each
    // window parsed and built as soon as it is cut. What it built is kept only if the
    // pre-scan found nothing wrong (a file with an unmatched closer or a bad character
    // returns no tree; its windows are parsed again below for their messages).
    size_t w = 0;
    if (file.text.size() >= kOverlapBytes) {
      Diagnostics built(diags.options());
      std::exception_ptr scanFailed;
      std::thread scanner([&] {
        try {
          prescan(lexer, input, lit, file, scanned, limits, scan, feed);
        } catch (...) {
          scanFailed = std::current_exception();
          feed.ended();
        }
      });
      struct Join {  // before anything this frame owns goes, however it is left
        std::thread& t;
        ~Join() {
          if (t.joinable()) t.join();
        }
      } join{scanner};
      std::optional<Unbuilt> unbuilt;
      w = quickWindows(file, scan, feed, lit, limits, diags.options(), [&](QuickWindow& q) {
        if (q.unbuilt && !unbuilt) unbuilt = q.unbuilt;
        if (unbuilt) return;
        built.append(*q.diags);
        builder.append(out, std::move(q.stmts), *q.tokens, q.last);
      });
      scanner.join();
      if (scanFailed) std::rethrow_exception(scanFailed);
      diags.append(scanned);
      if (scan.stop) return empty;
      if (scanned.errorCount() == 0) {
        if (unbuilt) throw *unbuilt;
        builderErrors += built.errorCount();
        diags.append(built);
      }
    } else {
      prescan(lexer, input, lit, file, scanned, limits, scan, feed);
      diags.append(scanned);
      if (scan.stop) return empty;
    }
    input.loadText({});  // the lexer's UTF-32 text is not needed any more
    const size_t windows = scan.starts.size();
    auto tokensOf = [&](size_t from, size_t to) {
      return (to < windows ? scan.starts[to].token : scan.tokens) - scan.starts[from].token;
    };
    while (w < windows) {
      if (reported && diags.tooManyErrors()) break;  // nothing more would be shown
      size_t end = w + 1;
      {
        auto source = StoredTokens::windows(file, scan, w, end);
        antlr4::CommonTokenStream tokens(source.get());
        GuardedParser parser(&tokens, parserDepth(limits), &parserDfa);
        quickParse(parser);
        CtlParser::ProgramContext* tree = nullptr;
        try {
          tree = parser.program();
        } catch (const antlr4::ParseCancellationException&) {
        } catch (const TooDeep&) {
          // Reported by the second stage, with the error strategy's recovery.
        }
        if (tree) {
          if (parseErrors() == 0) build(tree, tokens, end == windows);
          w = end;
          continue;
        }
      }
      // The second stage, from this window on.
      while (end < windows && tokensOf(w, end) < kErrorWindowTokens) ++end;
      auto source = StoredTokens::windows(file, scan, w, end);
      antlr4::CommonTokenStream tokens(source.get());
      GuardedParser parser(&tokens, parserDepth(limits), &parserDfa);
      parser.removeErrorListeners();
      parser.addErrorListener(&collector);
      std::set<size_t> quiet;  // the unmatched closers, as indices in this window
      for (size_t u : scan.unmatched)
        if (u >= scan.starts[w].token && u - scan.starts[w].token < tokensOf(w, end))
          quiet.insert(u - scan.starts[w].token);
      parser.setErrorHandler(
          std::make_shared<ErrorStrategy>(file, diags, std::move(quiet), reported, end < windows));
      parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
          antlr4::atn::PredictionMode::LL);
      CtlParser::ProgramContext* tree = nullptr;
      try {
        tree = parser.program();
      } catch (const TooDeep&) {
        reportTooDeep(file, diags, limits, parser.getCurrentToken());
        return empty;
      }
      // SLL may fail where full LL parses: then the window had no error after all.
      if (parseErrors() == 0) build(tree, tokens, end == windows);
      w = end;
    }
  } catch (const Unbuilt& u) {
    reportUnbuilt(file, diags, u);
    return empty;
  }
  if (parseErrors() > 0) return empty;
  builder.finish(out);
  return out;
}

std::unique_ptr<ast::Csg> parseCsgExpression(const std::vector<CsgWord>& words,
                                             std::string_view what, Diagnostics& diags,
                                             const ParseLimits& limits) {
  if (words.empty() || !words.front().range.file) return nullptr;
  const SourceFile& file = *words.front().range.file;
  antlr4::ANTLRInputStream noText;
  CtlLexer vocabulary(&noText);
  const Literals lit(vocabulary.getVocabulary());
  auto typeOf = [&](const std::string& w) {
    return w == "*"   ? lit.star
           : w == "+" ? lit.plus
           : w == "-" ? lit.minus
           : w == "(" ? lit.parenOpen
           : w == ")" ? lit.parenClose
                      : size_t(CtlLexer::IDENT);
  };
  // The limits of a script's display expression, before parsing (the parser's
  // recursion is on the C++ stack).
  int depth = 0;
  size_t terms = 0;
  std::vector<std::unique_ptr<Token>> tokens;
  size_t at = 0;  // a running character index: a token's length is what ranges need
  for (const CsgWord& w : words) {
    const size_t type = typeOf(w.text);
    if (type == lit.parenOpen && ++depth > limits.maxNesting) {
      diags.error(w.range, fmt::format("nesting deeper than {} levels of '('", limits.maxNesting),
                  DiagCode::TooDeep);
      return nullptr;
    }
    if (type == lit.parenClose && depth > 0) --depth;
    if (type == CtlLexer::IDENT && ++terms > limits.maxCsgTerms) {
      diags.error(w.range,
                  fmt::format("display expression has more than {} terms", limits.maxCsgTerms),
                  DiagCode::TooDeep);
      return nullptr;
    }
    auto t = std::make_unique<antlr4::CommonToken>(type, w.text);
    t->setLine(size_t(w.range.line));
    t->setCharPositionInLine(size_t(w.range.col - 1));
    const size_t len = size_t(std::max(w.range.endCol - w.range.col, 1));
    t->setStartIndex(at);
    t->setStopIndex(at + len - 1);
    at += len + 1;
    tokens.push_back(std::move(t));
  }
  antlr4::ListTokenSource source(std::move(tokens));
  antlr4::CommonTokenStream stream(&source);
  GuardedParser parser(&stream, parserDepth(limits));
  parser.removeErrorListeners();
  parser.setErrorHandler(std::make_shared<FirstError>());
  try {
    CtlParser::CsgExpressionContext* tree = parser.csgExpression();
    Builder builder(file, diags, lit.semicolon);
    return builder.csg(need(tree->csg(), tree, "an expression without its CSG"));
  } catch (const FirstError::Found& e) {
    reportCsgError(words, e.index, what, diags);
  } catch (const TooDeep&) {
    // Not past the pre-check above: kept so that no exception escapes.
    diags.error(words.front().range,
                fmt::format("nesting deeper than {} levels of '('", limits.maxNesting),
                DiagCode::TooDeep);
  } catch (const Unbuilt& u) {
    reportUnbuilt(file, diags, u);
  }
  return nullptr;
}

}  // namespace ctl

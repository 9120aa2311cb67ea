#include "compiler/syntax/parse.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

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
                  "invalid-utf8");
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
  ErrorStrategy(const SourceFile& f, Diagnostics& d, const std::set<size_t>& quiet)
      : file_(f), diags_(d), quiet_(quiet) {}

 protected:
  void report(antlr4::Parser* p, const Token* at, std::string msg,
              const antlr4::misc::IntervalSet& expected) {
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
    diags_.error(tokenRange(file_, at), std::move(msg), "syntax");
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
  const std::set<size_t>& quiet_;
  size_t lastIndex_ = static_cast<size_t>(-1);
  bool reported_ = false;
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
    diags_.error(r, "syntax error: " + msg, "syntax");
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

class GuardedParser : public CtlParser {
 public:
  GuardedParser(antlr4::TokenStream* in, int maxDepth) : CtlParser(in), maxDepth_(maxDepth) {}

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
};

// Parse tree -> AST, with typed methods (no std::any visitors).
class Builder {
 public:
  Builder(const SourceFile& f, Diagnostics& d, antlr4::CommonTokenStream& tokens)
      : file_(f), diags_(d), tokens_(tokens) {}

  ast::File build(CtlParser::ProgramContext* ctx) {
    ast::File out;
    out.source = &file_;
    for (auto* t : ctx->topStmt())
      if (t->stmt()) out.stmts.push_back(stmt(t->stmt()));
    attachComments(out);
    return out;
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

  ast::Stmt stmt(CtlParser::StmtContext* ctx) {
    ast::Stmt s;
    s.range = range(ctx);
    if (auto* d = dynamic_cast<CtlParser::DisplayStmtContext*>(ctx)) {
      s.head = "display";
      s.headRange = tokenRange(file_, d->getStart());
      if (d->csg()) s.csg = csg(d->csg());
      if (d->word()) {
        ast::Value w;
        w.kind = ast::Value::Kind::Word;
        w.text = d->word()->getText();
        w.range = range(d->word());
        s.values.push_back(std::move(w));
      }
      for (auto* v : d->value()) s.values.push_back(value(v));
    } else if (auto* p = dynamic_cast<CtlParser::PlainStmtContext*>(ctx)) {
      if (p->word()) {
        s.head = p->word()->getText();
        s.headRange = range(p->word());
      }
      if (p->binding() && p->binding()->word()) {
        s.binding = p->binding()->word()->getText();
        s.bindingRange = range(p->binding());
      }
      for (auto* v : p->value()) s.values.push_back(value(v));
      if (p->block()) s.block = block(p->block());
    }
    s.firstToken = ctx->getStart() ? ctx->getStart()->getTokenIndex() : 0;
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
    for (auto* s : ctx->stmt()) b->stmts.push_back(stmt(s));
    return b;
  }

  double parseNumber(const std::string& text, const SourceRange& r, bool negative) {
    errno = 0;
    double v = std::strtod(text.c_str(), nullptr);
    // Quote the number as written (with its sign), but not 10,000 digits of it.
    std::string shown =
        (negative ? "-" : "") + (text.size() > 24 ? text.substr(0, 20) + "..." : text);
    if (errno == ERANGE && std::isinf(v)) {
      diags_.error(r, fmt::format("number {} is too large", shown), "number-range");
      v = 0;
    } else if (errno == ERANGE && v == 0) {
      diags_.warning(r, fmt::format("number {} is too small to represent and becomes 0", shown),
                     "number-underflow");
    } else if (!std::isfinite(v)) {
      diags_.error(r, fmt::format("number {} is not finite", shown), "number-range");
      v = 0;
    }
    return negative ? -v : v;
  }

  double number(CtlParser::NumberContext* ctx, std::string* text) {
    bool neg = ctx->children.size() > 1;
    std::string t = ctx->NUMBER() ? ctx->NUMBER()->getText() : "0";
    if (text) *text = (neg ? "-" : "") + t;
    return parseNumber(t, range(ctx), neg);
  }

  ast::Value value(CtlParser::ValueContext* ctx) {
    using K = ast::Value::Kind;
    ast::Value v;
    v.range = range(ctx);
    if (auto* r = dynamic_cast<CtlParser::RangeValueContext*>(ctx)) {
      v.kind = K::Range;
      v.number = number(r->number(0), &v.text);
      if (r->number(1)) v.second = number(r->number(1), &v.secondText);
    } else if (auto* q = dynamic_cast<CtlParser::RatioValueContext*>(ctx)) {
      v.kind = K::Ratio;
      v.text = q->NUMBER(0)->getText();
      v.number = parseNumber(v.text, v.range, false);
      if (q->NUMBER(1)) {
        v.secondText = q->NUMBER(1)->getText();
        v.second = parseNumber(v.secondText, v.range, false);
      }
    } else if (auto* p = dynamic_cast<CtlParser::PercentValueContext*>(ctx)) {
      v.kind = K::Percent;
      v.number = number(p->number(), &v.text);
    } else if (auto* n = dynamic_cast<CtlParser::NumberValueContext*>(ctx)) {
      v.kind = K::Number;
      v.number = number(n->number(), &v.text);
    } else if (auto* s = dynamic_cast<CtlParser::StringValueContext*>(ctx)) {
      v.kind = K::String;
      v.text = unescape(s->STRING()->getText(), v.range);
    } else if (auto* vec = dynamic_cast<CtlParser::VectorValueContext*>(ctx)) {
      v.kind = K::Vector;
      for (auto* n : vec->number()) {
        std::string t;
        v.items.push_back(number(n, &t));
        v.itemTexts.push_back(t);
      }
    } else if (dynamic_cast<CtlParser::ArrowValueContext*>(ctx)) {
      v.kind = K::Arrow;
      v.text = "->";
    } else if (auto* w = dynamic_cast<CtlParser::WordValueContext*>(ctx)) {
      v.kind = K::Word;
      v.text = w->getText();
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
                       "string-escape");
          i += len - 1;
        }
      }
    }
    return out;
  }

  std::unique_ptr<ast::Csg> csg(CtlParser::CsgContext* ctx) {
    auto c = std::make_unique<ast::Csg>();
    c->range = range(ctx);
    if (auto* l = dynamic_cast<CtlParser::CsgLeafContext*>(ctx)) {
      c->name = l->getText();
    } else if (auto* p = dynamic_cast<CtlParser::CsgParenContext*>(ctx)) {
      if (!p->csg()) return c;
      c = csg(p->csg());
      c->parenthesized = true;
    } else if (auto* i = dynamic_cast<CtlParser::CsgIntersectContext*>(ctx)) {
      c->op = ast::Csg::Op::Intersection;
      c->left = csg(i->csg(0));
      if (i->csg(1)) c->right = csg(i->csg(1));
    } else if (auto* u = dynamic_cast<CtlParser::CsgUnionOrDiffContext*>(ctx)) {
      c->op = u->op && u->op->getText() == "+" ? ast::Csg::Op::Union : ast::Csg::Op::Difference;
      c->left = csg(u->csg(0));
      if (u->csg(1)) c->right = csg(u->csg(1));
    }
    return c;
  }

  void index(std::vector<ast::Stmt>& stmts) {
    for (auto& s : stmts) {
      byStart_[s.firstToken] = &s;
      byStop_[s.lastToken] = &s;
      if (s.block) {
        byOpen_[s.block->openToken] = s.block.get();
        byClose_[s.block->closeToken] = s.block.get();
        index(s.block->stmts);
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
  // statements are kept as "" entries (runs collapse to one).
  void attachComments(ast::File& file) {
    index(file.stmts);
    std::vector<std::string> buffer;
    int lastLine = 0;  // last line that held a significant token or a comment
    for (size_t i = 0; i < tokens_.size(); ++i) {
      Token* t = tokens_.get(i);
      size_t type = t->getType();
      int line = int(t->getLine());
      if (type == CtlLexer::LINE_COMMENT) {
        std::string text = t->getText();
        while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
          text.pop_back();
        Token* prev = nullptr;  // a significant token before it on its line
        for (size_t k = i; k-- > 0;) {
          Token* p = tokens_.get(k);
          if (int(p->getLine()) != line || p->getType() == CtlLexer::NL) break;
          if (p->getChannel() == Token::DEFAULT_CHANNEL && p->getText() != ";") {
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
            buffer.push_back(text);  // inside a statement broken by an error
          }
        } else {
          if (lastLine && line > lastLine + 1) buffer.push_back("");
          buffer.push_back(text);
        }
        lastLine = line;
        continue;
      }
      if (t->getChannel() != Token::DEFAULT_CHANNEL || type == CtlLexer::NL || t->getText() == ";")
        continue;
      if (lastLine && line > lastLine + 1) buffer.push_back("");
      if (auto st = byStart_.find(i); st != byStart_.end()) {
        st->second->leadingComments = std::move(buffer);
      } else if (auto cl = byClose_.find(i); cl != byClose_.end()) {
        cl->second->closingComments = std::move(buffer);
      } else if (type == Token::EOF) {
        file.trailingComments = std::move(buffer);
      }
      buffer.clear();
      lastLine = line;
    }
    trimFirst(file.stmts);
    trimBlanks(file.trailingComments, !file.stmts.empty());
  }

  const SourceFile& file_;
  Diagnostics& diags_;
  antlr4::CommonTokenStream& tokens_;
  std::map<size_t, ast::Stmt*> byStart_, byStop_;
  std::map<size_t, ast::Block*> byOpen_, byClose_;
};

}  // namespace
}  // namespace ctl

namespace ctl {

ast::File parse(const SourceFile& file, Diagnostics& diags, const ParseLimits& limits) {
  ast::File empty;
  empty.source = &file;
  // Errors from this file only: diags may already hold another file's.
  const size_t errorsBefore = diags.errorCount();
  if (file.text.size() > limits.maxFileBytes) {
    diags.error(SourceRange{&file, 0, 0, 0, 0},
                fmt::format("file is {} bytes; the limit is {} bytes", file.text.size(),
                            limits.maxFileBytes),
                "file-too-large");
    return empty;
  }
  if (!checkUtf8(file, diags)) return empty;

  antlr4::ANTLRInputStream input(file.text);
  CtlLexer lexer(&input);
  ErrorCollector collector(file, diags);
  lexer.removeErrorListeners();
  lexer.addErrorListener(&collector);
  antlr4::CommonTokenStream tokens(&lexer);
  tokens.fill();

  std::set<size_t> unmatched;  // closers reported here; the parser stays quiet on them
  // Before parsing: bad characters, and nesting deep enough to overflow ANTLR's
  // recursive descent (a stack overflow is a crash; this is a diagnostic).
  bool fatal = false;
  int depth = 0;
  std::string open;  // the brackets open at this point, innermost last
  size_t csgTerms = 0;
  bool inDisplay = false;
  for (size_t i = 0; i < tokens.size(); ++i) {
    Token* t = tokens.get(i);
    size_t type = t->getType();
    if (type == CtlLexer::BAD) {
      std::string text = t->getText();
      std::string what;
      if (text == "\"")
        what = "unterminated string (a string ends with '\"' on the same line)";
      else if (text == "/")
        what = "unexpected '/' (comments start with '//')";
      else if (static_cast<unsigned char>(text[0]) < 0x20 || text[0] == 0x7f)
        what = fmt::format("unexpected control character U+{:04X}",
                           static_cast<unsigned char>(text[0]));
      else
        what = fmt::format("unexpected character '{}'", text);
      if (!fatal || !diags.tooManyErrors()) diags.error(tokenRange(file, t), what, "bad-character");
      fatal = true;
      continue;
    }
    if (t->getText() == "{" || t->getText() == "(") {
      if (++depth > limits.maxNesting) {
        diags.error(tokenRange(file, t),
                    fmt::format("nesting deeper than {} levels of '{{' and '('", limits.maxNesting),
                    "too-deep");
        return empty;
      }
      open += t->getText();
    } else if (t->getText() == "}" || t->getText() == ")") {
      if (depth > 0) --depth;
      if (open.empty()) {
        unmatched.insert(i);
        if (!diags.tooManyErrors())
          diags.error(tokenRange(file, t),
                      fmt::format("unmatched '{}': no '{}' is open here", t->getText(),
                                  t->getText() == "}" ? "{" : "("),
                      "syntax");
      } else {
        open.pop_back();
      }
    }
    if (t->getText() == "display") {
      inDisplay = true;
      csgTerms = 0;
    } else if (type == CtlLexer::NL || t->getText() == ";") {
      inDisplay = false;
    } else if (inDisplay && type == CtlLexer::IDENT && ++csgTerms > limits.maxCsgTerms) {
      diags.error(tokenRange(file, t),
                  fmt::format("display expression has more than {} terms", limits.maxCsgTerms),
                  "too-deep");
      return empty;
    }
  }
  if (fatal) return empty;

  // A bracket level costs at most three rules ('a + b * (' in a display expression).
  GuardedParser parser(&tokens, 3 * std::max(limits.maxNesting, 0) + 16);
  parser.removeErrorListeners();
  parser.addErrorListener(&collector);
  parser.setErrorHandler(std::make_shared<ErrorStrategy>(file, diags, unmatched));
  // SLL prediction: no decision in this grammar depends on the calling context, so
  // SLL parses exactly as full LL would, and in linear time.
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
      antlr4::atn::PredictionMode::SLL);
  CtlParser::ProgramContext* tree = nullptr;
  try {
    tree = parser.program();
  } catch (const TooDeep&) {
    diags.error(tokenRange(file, parser.getCurrentToken()),
                fmt::format("nesting deeper than {} levels of '{{' and '('", limits.maxNesting),
                "too-deep");
    return empty;
  }
  if (diags.errorCount() > errorsBefore) return empty;
  Builder builder(file, diags, tokens);
  return builder.build(tree);
}

}  // namespace ctl

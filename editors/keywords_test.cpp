// The editors' keyword lists (editors/: VS Code's TextMate grammar, Vim's syntax, Emacs's
// mode) against the language's own words: the forms' statement words
// (ctl::formVocabulary, compiler/sema/forms), the loader's `import`, and the words quoted
// in grammar/Ctl.g4. A word added to a form and not to an editor, or left in an editor
// after the form dropped it, fails here by name.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "compiler/sema/forms.h"

namespace {

const std::string kRoot = CTL_SOURCE_ROOT;

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using Words = std::set<std::string>;

// The words an editor highlights as declarations: the top-level statements.
Words topLevel() {
  const auto vocabulary = ctl::formVocabulary();  // kept: .at() of a temporary would dangle
  Words w(vocabulary.at("top level").begin(), vocabulary.at("top level").end());
  w.insert("import");  // the loader's, not a form's (compiler/sema/check.cpp)
  return w;
}

// Every other statement word, in any block, and the grammar's quoted words ('display').
Words statements() {
  Words w;
  for (const auto& [context, words] : ctl::formVocabulary())
    if (context != "top level") w.insert(words.begin(), words.end());
  const std::string g4 = readAll(kRoot + "/grammar/Ctl.g4");
  static const std::regex quoted("'([a-z_]+)'");
  for (std::sregex_iterator it(g4.begin(), g4.end(), quoted), end; it != end; ++it)
    w.insert((*it)[1]);
  for (const auto& t : topLevel()) w.erase(t);
  return w;
}

Words split(const std::string& text, const std::string& separators) {
  Words w;
  std::string word;
  for (char c : text + separators.substr(0, 1)) {
    if (separators.find(c) != std::string::npos) {
      if (!word.empty()) w.insert(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return w;
}

// "\\b(?:a|b|c)\\b" → {a, b, c}
Words alternation(const std::string& match) {
  const size_t open = match.find("(?:"), close = match.find(')', open);
  EXPECT_NE(open, std::string::npos) << match;
  if (open == std::string::npos || close == std::string::npos) return {};
  return split(match.substr(open + 3, close - open - 3), "|");
}

Words textMate(const std::string& rule) {
  const auto j =
      nlohmann::json::parse(readAll(kRoot + "/editors/vscode/syntaxes/controller.tmLanguage.json"));
  return alternation(j.at("repository").at(rule).at("match").get<std::string>());
}

// Every `syntax keyword GROUP w1 w2 …` line of the Vim syntax file.
Words vim(const std::string& group) {
  std::istringstream in(readAll(kRoot + "/editors/vim/syntax/ctl.vim"));
  Words w;
  std::string line;
  const std::string head = "syntax keyword " + group + " ";
  while (std::getline(in, line))
    if (line.rfind(head, 0) == 0) {
      Words more = split(line.substr(head.size()), " ");
      w.insert(more.begin(), more.end());
    }
  return w;
}

// (defconst NAME '("a" "b" …)) in the Emacs mode.
Words emacs(const std::string& name) {
  const std::string el = readAll(kRoot + "/editors/emacs/controller-mode.el");
  const size_t at = el.find("(defconst " + name + "\n");
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return {};
  const size_t open = el.find("'(", at), close = el.find(')', open);
  Words w;
  static const std::regex str("\"([a-z_]+)\"");
  const std::string list = el.substr(open, close - open);
  for (std::sregex_iterator it(list.begin(), list.end(), str), end; it != end; ++it)
    w.insert((*it)[1]);
  return w;
}

void expectSame(const Words& editor, const Words& language, const std::string& where) {
  for (const auto& w : language)
    EXPECT_TRUE(editor.count(w)) << where << " lacks the word '" << w << "'";
  for (const auto& w : editor)
    EXPECT_TRUE(language.count(w)) << where << " has '" << w << "', which the language has not";
}

TEST(EditorKeywords, TheLanguageHasBothKinds) {
  EXPECT_TRUE(topLevel().count("scene"));
  EXPECT_TRUE(statements().count("fps"));
  EXPECT_TRUE(statements().count("display"));  // from the grammar
  EXPECT_FALSE(statements().count("cast"));    // a top-level word, highlighted as one
}

TEST(EditorKeywords, VsCodeGrammarMatchesTheForms) {
  expectSame(textMate("declarations"), topLevel(), "controller.tmLanguage.json declarations");
  expectSame(textMate("statements"), statements(), "controller.tmLanguage.json statements");
}

TEST(EditorKeywords, VimSyntaxMatchesTheForms) {
  expectSame(vim("ctlDeclaration"), topLevel(), "ctl.vim ctlDeclaration");
  expectSame(vim("ctlStatement"), statements(), "ctl.vim ctlStatement");
}

TEST(EditorKeywords, EmacsModeMatchesTheForms) {
  expectSame(emacs("controller-mode-declarations"), topLevel(), "controller-mode.el declarations");
  expectSame(emacs("controller-mode-statements"), statements(), "controller-mode.el statements");
}

}  // namespace

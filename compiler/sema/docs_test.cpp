// The examples of docs/language.md are checked, so the reference cannot drift from
// the compiler. Every fenced block whose info string starts with `ctl` is an example:
//
//   ```ctl prelude   once, near the top: declarations the other examples may use;
//                    it must check on its own, without errors or warnings
//   ```ctl           an example: checked together with the prelude, it gives no
//                    errors and no warnings
//   ```ctl warning   checked with the prelude: warnings, but no errors
//   ```ctl error     checked with the prelude: at least one error
//
// A ```text diagnostics block right after a `ctl error` or `ctl warning` block is
// that example's output, exactly as `ctl check example.ctl` prints it.
//
// An example is checked as the file `example.ctl` with the prelude imported (the
// import is added after the example's last line, so line numbers are the
// example's own; an example with a syntax error is checked alone), and docs/ as
// an include folder, so `import "lib/props.ctl"`
// finds docs/lib/props.ctl. Every example that parses must also be in canonical
// layout: ctl::format(parse(text)) == text.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/sema/check.h"
#include "compiler/sema/forms.h"
#include "compiler/syntax/diagnostic_codes.h"
#include "compiler/syntax/diagnostics.h"
#include "compiler/syntax/format.h"
#include "compiler/syntax/parse.h"
#include "compiler/syntax/source.h"

namespace fs = std::filesystem;

namespace {

const std::string kDocsDir = CTL_TEST_DATA "/../docs";
const std::string kDoc = kDocsDir + "/language.md";

struct Example {
  std::string kind;  // "", "prelude", "error", "warning"
  std::string text;  // the block's lines, each ending in '\n'
  int line = 0;      // of the opening fence in the doc, for messages
  bool hasOutput = false;
  std::string output;  // the ```text diagnostics block that follows it
};

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  size_t i = 0;
  while (i < s.size() && s[i] == ' ') ++i;
  return s.substr(i);
}

struct Doc {
  std::vector<Example> examples;
  std::vector<std::string> problems;  // malformed fences
};

Doc extract(const std::string& markdown) {
  Doc doc;
  std::istringstream in(markdown);
  std::string line;
  int number = 0;
  bool inFence = false;
  std::string info;
  int fenceLine = 0;
  std::string body;
  bool lastWasCtl = false;  // the previous fenced block was a ctl error/warning example
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("```", 0) != 0) {
      if (inFence) body += line + "\n";
      continue;
    }
    if (!inFence) {
      inFence = true;
      info = trim(line.substr(3));
      fenceLine = number;
      body.clear();
      continue;
    }
    if (trim(line) != "```") {
      doc.problems.push_back("line " + std::to_string(number) + ": a fence inside a fenced block");
      continue;
    }
    inFence = false;
    if (info == "ctl" || info.rfind("ctl ", 0) == 0) {
      Example e;
      e.kind = info == "ctl" ? "" : trim(info.substr(4));
      e.text = body;
      e.line = fenceLine;
      if (e.kind != "" && e.kind != "prelude" && e.kind != "error" && e.kind != "warning")
        doc.problems.push_back("line " + std::to_string(fenceLine) + ": unknown example kind '" +
                               e.kind + "'");
      doc.examples.push_back(e);
      lastWasCtl = e.kind == "error" || e.kind == "warning";
    } else if (info == "text diagnostics") {
      if (!lastWasCtl || doc.examples.back().hasOutput)
        doc.problems.push_back(
            "line " + std::to_string(fenceLine) +
            ": a diagnostics block must follow a `ctl error` or `ctl warning` block");
      else {
        doc.examples.back().hasOutput = true;
        doc.examples.back().output = body;
      }
      lastWasCtl = false;
    } else {
      lastWasCtl = false;
    }
  }
  if (inFence) doc.problems.push_back("line " + std::to_string(fenceLine) + ": unclosed fence");
  return doc;
}

const Doc& theDoc() {
  static const Doc doc = extract(readAll(kDoc));
  return doc;
}

const Example* prelude() {
  for (const auto& e : theDoc().examples)
    if (e.kind == "prelude") return &e;
  return nullptr;
}

// The prelude as a file of its own, so that examples import it; removed at exit.
struct PreludeFile {
  std::string path;
  PreludeFile() {
    fs::path p =
        fs::path(testing::TempDir()) / ("ctl_docs_prelude_" + std::to_string(getpid()) + ".ctl");
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    if (prelude()) out << prelude()->text;
    path = fs::absolute(p).string();
  }
  ~PreludeFile() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

const std::string& preludePath() {
  static const PreludeFile file;
  return file.path;
}

struct Result {
  size_t errors = 0, warnings = 0;
  std::string printed;
};

Result check(const std::string& text) {
  ctl::Diagnostics diags;
  ctl::SourceSet sources;
  ctl::CheckOptions options;
  options.searchPath = {kDocsDir};
  ctl::checkText("example.ctl", text, sources, diags, options);
  std::ostringstream out;
  diags.print(out);
  return {diags.errorCount(), diags.warningCount(), out.str()};
}

std::string where(const Example& e) {
  return "docs/language.md:" + std::to_string(e.line);
}

TEST(DocsLanguage, FencesAreWellFormed) {
  ASSERT_FALSE(readAll(kDoc).empty()) << "cannot read " << kDoc;
  for (const auto& p : theDoc().problems) ADD_FAILURE() << "docs/language.md " << p;
}

TEST(DocsLanguage, HasOnePreludeAndManyExamples) {
  int preludes = 0, errors = 0;
  for (const auto& e : theDoc().examples) {
    preludes += e.kind == "prelude";
    errors += e.kind == "error";
  }
  EXPECT_EQ(preludes, 1);
  EXPECT_GE(theDoc().examples.size(), 50u);
  EXPECT_GE(errors, 5);
}

TEST(DocsLanguage, PreludeChecksOnItsOwn) {
  ASSERT_NE(prelude(), nullptr);
  Result r = check(prelude()->text);
  EXPECT_EQ(r.errors + r.warnings, 0u) << where(*prelude()) << ": the prelude\n" << r.printed;
}

TEST(DocsLanguage, ExamplesCheck) {
  for (const auto& e : theDoc().examples) {
    if (e.kind == "prelude") continue;
    // An example that does not parse is checked alone, as `ctl check` would see it
    // (the prelude cannot change a syntax error, and the added import line could
    // change where the parser stops).
    ctl::SourceFile alone("example.ctl", e.text);
    ctl::Diagnostics syntax;
    ctl::parse(alone, syntax);
    std::string text = e.text;
    if (!syntax.hasErrors()) text += "import \"" + preludePath() + "\"\n";
    Result r = check(text);
    if (e.kind == "") {
      EXPECT_EQ(r.errors + r.warnings, 0u) << where(e) << ": this example should check cleanly\n"
                                           << e.text << "---\n"
                                           << r.printed;
    } else if (e.kind == "warning") {
      EXPECT_EQ(r.errors, 0u) << where(e) << ": this example should give warnings only\n"
                              << r.printed;
      EXPECT_GT(r.warnings, 0u) << where(e) << ": this example should give a warning\n" << e.text;
    } else if (e.kind == "error") {
      EXPECT_GT(r.errors, 0u) << where(e) << ": this example should give an error\n" << e.text;
    }
    if (e.hasOutput) {
      EXPECT_EQ(r.printed, e.output) << where(e) << ": the output shown is not what ctl prints";
    }
  }
}

TEST(DocsLanguage, ExamplesAreCanonical) {
  for (const auto& e : theDoc().examples) {
    ctl::SourceFile file("example.ctl", e.text);
    ctl::Diagnostics diags;
    ctl::ast::File tree = ctl::parse(file, diags);
    if (diags.hasErrors()) {
      // Only an error example may fail to parse (its error may be the point).
      EXPECT_EQ(e.kind, "error") << where(e) << ": this example does not parse";
      continue;
    }
    EXPECT_EQ(ctl::format(tree), e.text) << where(e) << ": not in canonical layout (ctl fmt)";
  }
}

// The rows `| `code` | severity | … |` of one section of the reference, in order.
std::vector<std::vector<std::string>> tableRows(const std::string& section) {
  std::string doc = readAll(kDoc);
  size_t start = doc.find("\n" + section);
  size_t end = start == std::string::npos ? start : doc.find("\n## ", start + 1);
  std::istringstream in(doc.substr(start == std::string::npos ? doc.size() : start,
                                   end == std::string::npos ? std::string::npos : end - start));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    size_t i = 1;
    while (i < line.size()) {
      size_t j = line.find(" |", i);
      if (j == std::string::npos) break;
      cells.push_back(trim(line.substr(i, j - i)));
      i = j + 2;
    }
    rows.push_back(cells);
  }
  return rows;
}

// §9 lists every diagnostic code from the registry (compiler/syntax/diagnostic_codes.h).
TEST(DocsLanguage, DiagnosticCodesAgreeWithTheRegistry) {
  auto rows = tableRows("## 9. Diagnostics");
  const auto& codes = ctl::diagCodes();
  ASSERT_EQ(rows.size(), codes.size())
      << "§9 lists " << rows.size() << " codes, the registry " << codes.size();
  for (size_t i = 0; i < codes.size(); ++i) {
    const auto& c = codes[i];
    std::string severity = c.severity == ctl::Severity::Warning ? "warning" : "error";
    std::string doc(c.doc);
    for (size_t at = 0; (at = doc.find('|', at)) != std::string::npos; at += 2)
      doc.replace(at, 1, "\\|");
    ASSERT_EQ(rows[i].size(), 3u) << "row " << i;
    EXPECT_EQ(rows[i][0], "`" + std::string(c.code) + "`") << "row " << i;
    EXPECT_EQ(rows[i][1], severity) << c.code;
    EXPECT_EQ(rows[i][2], doc) << c.code;
  }
}

// The reference's names for the contexts the forms call otherwise.
const std::map<std::string, std::string> kContextNamed = {{"cast", "cast member"},
                                                          {"path … on", "path of"}};

// A §12 row's first cell, as the reference writes a context: `scene`, `cast`, top level.
std::string contextCell(const std::string& context) {
  if (context == "top level") return context;
  for (const auto& [doc, form] : kContextNamed)
    if (form == context) return "`" + doc + "`";
  return "`" + context + "`";
}

// §12's quick table lists, for each context, the words its forms take, and its usage
// table each form's usage line and meaning (the forms are the one source:
// ctl::formDocs reads them from the forms themselves; `ctl help forms` prints them).
TEST(DocsLanguage, QuickReferenceAgreesWithTheForms) {
  std::string doc = readAll(kDoc);
  size_t start = doc.find("\n## 12. Quick reference");
  ASSERT_NE(start, std::string::npos);
  std::istringstream in(doc.substr(start));
  const std::string usageHeader = "| Context | Usage | Meaning |";
  std::map<std::string, std::set<std::string>> documented;
  std::vector<std::string> usageRows;
  bool inUsage = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line == usageHeader) inUsage = true;
    if (line.rfind("| ", 0) != 0 || line.rfind("| Context", 0) == 0) continue;
    if (inUsage) {
      usageRows.push_back(line);
      continue;
    }
    size_t bar = line.find(" | ", 2);
    ASSERT_NE(bar, std::string::npos) << line;
    std::string context = line.substr(2, bar - 2);
    context.erase(std::remove(context.begin(), context.end(), '`'), context.end());
    if (context == "shots") continue;  // a shot is a camera's name, not a form
    if (auto it = kContextNamed.find(context); it != kContextNamed.end()) context = it->second;
    std::set<std::string>& words = documented[context];
    std::string cell = line.substr(bar + 3);
    for (size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a)) {
      size_t b = cell.find('`', a + 1);
      if (b == std::string::npos) break;
      words.insert(cell.substr(a + 1, b - a - 1));
      a = b + 1;
    }
  }
  const auto forms = ctl::formVocabulary();
  for (const auto& [context, words] : forms) {
    auto it = documented.find(context);
    if (it == documented.end()) {
      ADD_FAILURE() << "§12 has no row for the context '" << context << "'";
      continue;
    }
    for (const auto& w : words)
      EXPECT_TRUE(it->second.count(w)) << "§12 '" << context << "' lacks `" << w << "`";
    for (const auto& w : it->second)
      EXPECT_TRUE(words.count(w)) << "§12 '" << context << "' lists `" << w
                                  << "`, which no form there takes";
  }
  for (const auto& [context, words] : documented)
    EXPECT_TRUE(forms.count(context)) << "§12 lists a context '" << context << "' no form has";

  // The usage table: one row per form, in formDocs' order, each cell as the form gives it.
  std::vector<std::string> expected;
  for (const auto& f : ctl::formDocs()) {
    EXPECT_FALSE(f.usage.empty() || f.doc.empty())
        << "the form '" << f.word << "' in " << f.context << " has no usage or doc";
    std::string usage = f.usage;
    for (size_t at = 0; (at = usage.find('|', at)) != std::string::npos; at += 2)
      usage.replace(at, 1, "\\|");  // a table cell's '|', even in code
    expected.push_back("| " + contextCell(f.context) + " | `" + usage + "` | " + f.doc + " |");
  }
  std::string table;
  for (const auto& row : expected) table += row + "\n";
  EXPECT_EQ(usageRows, expected) << "§12's usage table should read:\n"
                                 << usageHeader << "\n|---------|-------|---------|\n"
                                 << table;
}

}  // namespace

// Vim's filetype detection (editors/vim/ftdetect/ctl.vim), in a real Vim run headless:
// a Controller script is `ctl`, a Color Transformation Language file with the same
// extension is not. Skipped where no vim is installed (scripts/setup installs it).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const std::string kRoot = CTL_SOURCE_ROOT;

bool haveVim() {
  return std::system("command -v vim >/dev/null 2>&1") == 0;
}

// Single-quoted for the shell.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The filetype a fresh Vim (no vimrc, the repository's editors/vim on its runtimepath)
// gives FILE: EXPRESSION evaluated there, after the Ex command BEFORE if given.
std::string vimEval(const fs::path& file, const std::string& expression,
                    const std::string& before = "") {
  const fs::path out = fs::temp_directory_path() /
                       ("ctl-vim-" + std::to_string(::getpid()) + "-" +
                        std::to_string(std::hash<std::string>{}(file.string() + expression)));
  const std::string cmd = "vim -Nu NONE -i NONE -n -es --cmd " +
                          quoted("set rtp^=" + kRoot + "/editors/vim") + " --cmd " +
                          quoted("filetype plugin indent on") + " --cmd " + quoted("syntax on") +
                          (before.empty() ? "" : " -c " + quoted(before)) + " -c " +
                          quoted("call writefile([" + expression + "], '" + out.string() + "')") +
                          " -c qa! " + quoted(file.string()) + " </dev/null >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream in(out);
  std::string value;
  std::getline(in, value);
  fs::remove(out);
  return value;
}

fs::path scratch(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("ctl-vim-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(VimFiletype, ControllerScriptsAreCtl) {
  if (!haveVim()) GTEST_SKIP() << "vim is not installed (scripts/setup installs it)";
  EXPECT_EQ(vimEval(kRoot + "/examples/procession.ctl", "&filetype"), "ctl");
  EXPECT_EQ(vimEval(kRoot + "/stdlib/materials.ctl", "&filetype"), "ctl");
  EXPECT_EQ(vimEval(kRoot + "/stdlib/cast/robot.ctl", "&filetype"), "ctl");
}

TEST(VimFiletype, ColourTransformsAreNotCtl) {
  if (!haveVim()) GTEST_SKIP() << "vim is not installed (scripts/setup installs it)";
  // An ACES-style Color Transformation Language snippet: C-like, module imports.
  const fs::path colour = scratch(
      "odt.ctl", R"(// <ACEStransformID>ODT.Academy.Rec709_100nits_dim.a1.0.3</ACEStransformID>
import "ACESlib.Utilities";
import "ACESlib.Transform_Common";

const float DIM_SURROUND_GAMMA = 0.9811;

void main(input varying float rIn, input varying float gIn, input varying float bIn,
          output varying float rOut, output varying float gOut, output varying float bOut)
{
  float aces[3] = {rIn, gIn, bIn};
  rOut = aces[0]; gOut = aces[1]; bOut = aces[2];
}
)");
  const std::string filetype = vimEval(colour, "&filetype");
  EXPECT_NE(filetype, "ctl");
  EXPECT_EQ(vimEval(colour, "exists('b:current_syntax') ? b:current_syntax : ''"), filetype);
}

TEST(VimFiletype, SyntaxAndIndentLoadForAScript) {
  if (!haveVim()) GTEST_SKIP() << "vim is not installed (scripts/setup installs it)";
  const fs::path script = scratch(
      "nested.ctl",
      "scene \"s\" {\nstart 1\n}\nmodel m {\nprimitive p = sphere {\ncenter (0, 1, 0)\n}\n}\n");
  EXPECT_EQ(vimEval(script, "b:current_syntax"), "ctl");
  // Re-indented whole (gg=G): line 6 sits two braces deep, line 7 closes one of them.
  EXPECT_EQ(vimEval(script, "join(map(range(1, 8), 'indent(v:val)'), ' ')", "normal! gg=G"),
            "0 2 0 0 2 4 2 0");
  EXPECT_EQ(vimEval(script, "synIDattr(synID(1, 1, 1), 'name')"), "ctlDeclaration");
  EXPECT_EQ(vimEval(script, "synIDattr(synID(2, 1, 1), 'name')"), "ctlStatement");
}

}  // namespace

// Recorded exchanges: the bytes an editor sends, through the framing, to the server, and
// the messages it answers with.
#include "lsp/server.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "compiler/sema/forms.h"
#include "lsp/position.h"

namespace ctl::lsp {
namespace {

// A script beside the stdlib's parent is not needed: `import "stdlib/…"` always finds it.
const char* kScript = R"(import "stdlib/cast/robot.ctl"

scene "t" { start 1; end 30 }
track aisle = bspline (-7, -7) (-5, 0) (0, 4) (6, 5)
cast robbie = robot { height 0 }
path robbie on aisle {
  accelerate 9 frames for 2.5
  constant 10 frames
  hold 5 frames
}
camera front { at (0, 9, -18); zoom 40deg -> 50deg frames 1..20 }
)";

struct Session {
  std::vector<Json> out;
  Server server{[this](const Json& m) { out.push_back(m); }, {}};
  FrameDecoder decoder;
  int nextId = 1;

  // Sends the bytes of these messages and returns what the server said, pending
  // diagnostics included.
  std::vector<Json> send(const std::string& bytes) {
    out.clear();
    decoder.feed(bytes);
    Json m;
    while (decoder.next(m)) server.handle(m);
    for (; !decoder.errors().empty(); decoder.errors().pop_front())
      server.badMessage(decoder.errors().front());
    server.publishPending();
    return out;
  }
  std::string request(const std::string& method, Json params) {
    return encodeMessage(
        {{"jsonrpc", "2.0"}, {"id", nextId++}, {"method", method}, {"params", std::move(params)}});
  }
  static std::string notify(const std::string& method, Json params) {
    return encodeMessage({{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  }
  void start() {
    send(request("initialize", {{"processId", nullptr}, {"capabilities", Json::object()}}) +
         notify("initialized", Json::object()));
  }
};

const std::string kUri = "file:///tmp/ctl-lsp-test/scene.ctl";

Json openParams(const std::string& text) {
  return {{"textDocument", {{"uri", kUri}, {"languageId", "ctl"}, {"version", 1}, {"text", text}}}};
}

Json at(int line, int character) {
  return {{"textDocument", {{"uri", kUri}}},
          {"position", {{"line", line}, {"character", character}}}};
}

TEST(LspServer, InitializeAnswersCapabilities) {
  Session s;
  auto got = s.send(s.request("initialize", {{"capabilities", Json::object()}}));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["id"], 1);
  const Json& caps = got[0]["result"]["capabilities"];
  EXPECT_EQ(caps["textDocumentSync"], Json::parse(R"({"openClose":true,"change":1})"));
  EXPECT_EQ(caps["hoverProvider"], true);
  EXPECT_EQ(caps["definitionProvider"], true);
  EXPECT_EQ(caps["documentFormattingProvider"], true);
}

TEST(LspServer, RequestsBeforeInitializeAndUnknownMethodsAreErrors) {
  Session s;
  auto got = s.send(s.request("textDocument/hover", at(0, 0)));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["error"]["code"], -32002);
  s.start();
  got = s.send(s.request("textDocument/frobnicate", Json::object()));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["error"]["code"], -32601);
  // Bad params are an error reply, not a crash.
  got = s.send(s.request("textDocument/hover", {{"textDocument", 5}}));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["error"]["code"], -32602);
  // A body that is not JSON: a parse error with a null id.
  got = s.send("Content-Length: 3\r\n\r\n{x}");
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["error"]["code"], -32700);
  EXPECT_TRUE(got[0]["id"].is_null());
}

TEST(LspServer, ShutdownThenExit) {
  Session s;
  s.start();
  auto got = s.send(s.request("shutdown", nullptr));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].contains("result"));
  EXPECT_TRUE(got[0]["result"].is_null());
  EXPECT_FALSE(s.server.exited());
  s.send(Session::notify("exit", nullptr));
  EXPECT_TRUE(s.server.exited());
  EXPECT_EQ(s.server.exitCode(), 0);
}

TEST(LspServer, ExitWithoutShutdownIsCodeOne) {
  Session s;
  s.start();
  s.send(Session::notify("exit", nullptr));
  EXPECT_TRUE(s.server.exited());
  EXPECT_EQ(s.server.exitCode(), 1);
}

TEST(LspServer, ACleanScriptPublishesNoDiagnostics) {
  Session s;
  s.start();
  auto got = s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["method"], "textDocument/publishDiagnostics");
  EXPECT_EQ(got[0]["params"]["uri"], kUri);
  EXPECT_EQ(got[0]["params"]["version"], 1);
  EXPECT_EQ(got[0]["params"]["diagnostics"], Json::array());
}

TEST(LspServer, ATypoIsPublishedAsCtlCheckReportsIt) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  std::string typo = kScript;
  typo.replace(typo.find("= robot {"), 9, "= robt {");
  auto got = s.send(Session::notify(
      "textDocument/didChange",
      {{"textDocument", {{"uri", kUri}, {"version", 2}}}, {"contentChanges", {{{"text", typo}}}}}));
  ASSERT_EQ(got.size(), 1u);
  const Json& params = got[0]["params"];
  EXPECT_EQ(params["version"], 2);
  // `ctl check` says: scene.ctl:5:15: error: unknown model 'robt'; did you mean 'robot'?
  EXPECT_EQ(params["diagnostics"], Json::parse(R"([{
      "range": {"start": {"line": 4, "character": 14}, "end": {"line": 4, "character": 18}},
      "severity": 1, "source": "ctl", "code": "unknown-name",
      "message": "unknown model 'robt'; did you mean 'robot'?"}])"));
}

TEST(LspServer, NotesBecomeRelatedInformation) {
  Session s;
  s.start();
  std::string text = "material red {}\nmaterial red {}\n";
  auto got = s.send(Session::notify("textDocument/didOpen", openParams(text)));
  ASSERT_EQ(got.size(), 1u);
  const Json& d = got[0]["params"]["diagnostics"];
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0]["code"], "duplicate-name");
  ASSERT_EQ(d[0]["relatedInformation"].size(), 1u);
  EXPECT_EQ(d[0]["relatedInformation"][0]["location"]["uri"], kUri);
  EXPECT_EQ(d[0]["relatedInformation"][0]["location"]["range"]["start"]["line"], 0);
}

TEST(LspServer, ChangesAreDebouncedIntoOneCheck) {
  Session s;
  s.start();
  std::string bytes = Session::notify("textDocument/didOpen", openParams("material a {}\n"));
  for (int v = 2; v <= 5; ++v)
    bytes += Session::notify("textDocument/didChange",
                             {{"textDocument", {{"uri", kUri}, {"version", v}}},
                              {"contentChanges", {{{"text", "material a {}\nmaterial a {}\n"}}}}});
  auto got = s.send(bytes);
  ASSERT_EQ(got.size(), 1u);  // one publication, of the last version
  EXPECT_EQ(got[0]["params"]["version"], 5);
  EXPECT_EQ(got[0]["params"]["diagnostics"].size(), 1u);
  // Nothing is due until the quiet time has passed.
  Session t;
  t.start();
  t.out.clear();
  t.decoder.feed(Session::notify("textDocument/didOpen", openParams("material a {}\n")));
  Json m;
  while (t.decoder.next(m)) t.server.handle(m);
  ASSERT_TRUE(t.server.nextDeadline().has_value());
  t.server.publishDue(*t.server.nextDeadline() - std::chrono::milliseconds(1));
  EXPECT_TRUE(t.out.empty());
  t.server.publishDue(*t.server.nextDeadline());
  EXPECT_EQ(t.out.size(), 1u);
}

TEST(LspServer, DefinitionAcrossImportsIntoTheStdlib) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  // `robot` in `cast robbie = robot` (line 5, 0-based 4).
  auto got = s.send(s.request("textDocument/definition", at(4, 16)));
  ASSERT_EQ(got.size(), 1u);
  const Json& loc = got[0]["result"];
  EXPECT_NE(loc["uri"].get<std::string>().find("stdlib/cast/robot.ctl"), std::string::npos);
  // `aisle` in the path goes to the track.
  got = s.send(s.request("textDocument/definition", at(5, 17)));
  EXPECT_EQ(got[0]["result"]["uri"], kUri);
  EXPECT_EQ(got[0]["result"]["range"]["start"], Json::parse(R"({"line":3,"character":6})"));
}

TEST(LspServer, DefinitionOfSetsMaterialsAndLightsInTheStdlib) {
  Session s;
  s.start();
  s.send(Session::notify(
      "textDocument/didOpen",
      openParams("import \"stdlib/sets/studio.ctl\"\nimport \"stdlib/cast/robot.ctl\"\n"
                 "scene \"t\" { start 1; end 10; set studio }\n"
                 "cast b = robot { scheme red_metal = blue_metal }\n")));
  auto where = [&](int line, int character) {
    Json r = s.send(s.request("textDocument/definition", at(line, character)))[0]["result"];
    std::string uri = r["uri"];
    return uri.substr(uri.find("stdlib/")) + ":" +
           std::to_string(r["range"]["start"]["line"].get<int>());
  };
  EXPECT_EQ(where(2, 38).substr(0, 23), "stdlib/sets/studio.ctl:");  // set studio
  EXPECT_EQ(where(3, 24).substr(0, 21), "stdlib/materials.ctl:");    // red_metal
  EXPECT_EQ(where(3, 37).substr(0, 21), "stdlib/materials.ctl:");    // blue_metal
  // References of a material reach the stdlib's own uses of it.
  Json params = at(3, 37);
  params["context"] = {{"includeDeclaration", false}};
  auto refs = s.send(s.request("textDocument/references", params))[0]["result"];
  EXPECT_GE(refs.size(), 1u);
}

TEST(LspServer, ReferencesOfATrack) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  Json params = at(3, 7);
  params["context"] = {{"includeDeclaration", true}};
  auto got = s.send(s.request("textDocument/references", params));
  ASSERT_EQ(got[0]["result"].size(), 2u);
  params["context"]["includeDeclaration"] = false;
  got = s.send(s.request("textDocument/references", params));
  ASSERT_EQ(got[0]["result"].size(), 1u);
  EXPECT_EQ(got[0]["result"][0]["range"]["start"]["line"], 5);
}

TEST(LspServer, HoverOnANameShowsItsDefinition) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  auto got = s.send(s.request("textDocument/hover", at(5, 6)));  // `robbie` in the path
  std::string md = got[0]["result"]["contents"]["value"];
  EXPECT_NE(md.find("**cast member** `robbie`"), std::string::npos) << md;
  EXPECT_NE(md.find("cast robbie = robot { height 0 }"), std::string::npos) << md;
}

TEST(LspServer, HoverOnAKeywordShowsItsUsageAndDocFromTheFormTable) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  auto got = s.send(s.request("textDocument/hover", at(2, 1)));  // `scene`
  std::string md = got[0]["result"]["contents"]["value"];
  const FormDoc* scene = nullptr;
  const auto docs = formDocs();
  for (const auto& f : docs)
    if (f.context == "top level" && f.word == "scene") scene = &f;
  ASSERT_NE(scene, nullptr);
  ASSERT_FALSE(scene->usage.empty());
  EXPECT_NE(md.find("**scene** — " + scene->doc), std::string::npos) << md;
  EXPECT_NE(md.find(scene->usage), std::string::npos) << md;
}

TEST(LspServer, HoverOnAMotionSegmentShowsItsPlan) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  auto got = s.send(s.request("textDocument/hover", at(6, 4)));  // `accelerate`
  std::string md = got[0]["result"]["contents"]["value"];
  EXPECT_NE(md.find("**accelerate**"), std::string::npos) << md;
  EXPECT_NE(md.find("frames 2..10 (9 frames)"), std::string::npos) << md;
  EXPECT_NE(md.find("distance 2.500"), std::string::npos) << md;
  EXPECT_NE(md.find("method: trigonometric"), std::string::npos) << md;
}

TEST(LspServer, HoverOnAKeyShowsItsPlannedValues) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  auto got = s.send(s.request("textDocument/hover", at(10, 35)));  // `zoom`
  std::string md = got[0]["result"]["contents"]["value"];
  EXPECT_NE(md.find("`front` zoom over frames 1..20: 40 → 50"), std::string::npos) << md;
}

TEST(LspServer, FormattingIsCtlFmt) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams("material   red {}\n\n\n")));
  auto got = s.send(s.request("textDocument/formatting",
                              {{"textDocument", {{"uri", kUri}}}, {"options", {{"tabSize", 2}}}}));
  EXPECT_EQ(got[0]["result"], Json::parse(R"([{"range":{"start":{"line":0,"character":0},
      "end":{"line":3,"character":0}}, "newText":"material red {}\n"}])"));
  // A script that does not parse is not rewritten: the reply says why.
  s.send(Session::notify("textDocument/didChange",
                         {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                          {"contentChanges", {{{"text", "material red {\n"}}}}}));
  got = s.send(s.request("textDocument/formatting", {{"textDocument", {{"uri", kUri}}}}));
  EXPECT_EQ(got[0]["error"]["code"], -32803);
}

TEST(LspServer, DocumentSymbolsOutlineTheScript) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  auto got = s.send(s.request("textDocument/documentSymbol", {{"textDocument", {{"uri", kUri}}}}));
  std::vector<std::string> names;
  for (const auto& sym : got[0]["result"]) names.push_back(sym["name"]);
  EXPECT_EQ(names,
            (std::vector<std::string>{"scene \"t\"", "aisle", "robbie", "path robbie", "front"}));
}

TEST(LspServer, CloseClearsDiagnostics) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen", openParams("material a {}\nmaterial a {}\n")));
  auto got = s.send(Session::notify("textDocument/didClose", {{"textDocument", {{"uri", kUri}}}}));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["params"]["diagnostics"], Json::array());
}

TEST(LspServer, QuickFixesForDidYouMeanAndAddImport) {
  Session s;
  s.start();
  // `robt` is a typo of `robot`; `robot` itself is not imported: the stdlib defines it.
  std::string text = "import \"stdlib/cast/robot.ctl\"\ncast a = robt\n";
  s.send(Session::notify("textDocument/didOpen", openParams(text)));
  Json range = {{"start", {{"line", 1}, {"character", 9}}},
                {"end", {{"line", 1}, {"character", 9}}}};
  auto got =
      s.send(s.request("textDocument/codeAction", {{"textDocument", {{"uri", kUri}}},
                                                   {"range", range},
                                                   {"context", {{"diagnostics", Json::array()}}}}));
  ASSERT_EQ(got[0]["result"].size(), 1u) << got[0].dump(2);
  const Json& fix = got[0]["result"][0];
  EXPECT_EQ(fix["title"], "Change 'robt' to 'robot'");
  EXPECT_EQ(fix["edit"]["changes"][kUri][0], Json::parse(R"({"newText":"robot",
      "range":{"start":{"line":1,"character":9},"end":{"line":1,"character":13}}})"));

  s.send(Session::notify("textDocument/didChange",
                         {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                          {"contentChanges", {{{"text", "cast a = robot\n"}}}}}));
  range = {{"start", {{"line", 0}, {"character", 10}}}, {"end", {{"line", 0}, {"character", 10}}}};
  got =
      s.send(s.request("textDocument/codeAction", {{"textDocument", {{"uri", kUri}}},
                                                   {"range", range},
                                                   {"context", {{"diagnostics", Json::array()}}}}));
  ASSERT_EQ(got[0]["result"].size(), 1u) << got[0].dump(2);
  EXPECT_EQ(got[0]["result"][0]["title"], "Add import \"stdlib/cast/robot.ctl\"");
  EXPECT_EQ(got[0]["result"][0]["edit"]["changes"][kUri][0]["newText"],
            "import \"stdlib/cast/robot.ctl\"\n");
}

std::vector<std::string> labels(const Json& reply) {
  std::vector<std::string> out;
  for (const auto& item : reply["result"]["items"]) out.push_back(item["label"]);
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(LspServer, CompletionOffersWhatIsValidAtTheCursor) {
  Session s;
  s.start();
  std::string text = kScript;
  text.replace(text.find("  hold 5 frames"), 15, "  ho");
  s.send(Session::notify("textDocument/didOpen", openParams(kScript)));
  s.send(Session::notify(
      "textDocument/didChange",
      {{"textDocument", {{"uri", kUri}, {"version", 2}}}, {"contentChanges", {{{"text", text}}}}}));
  // A statement word inside a path: its segments, not the top level's words.
  auto words = labels(s.send(s.request("textDocument/completion", at(8, 4)))[0]);
  EXPECT_TRUE(has(words, "hold"));
  EXPECT_TRUE(has(words, "accelerate"));
  EXPECT_FALSE(has(words, "scene"));
  // At the top level: the top level's words.
  words = labels(s.send(s.request("textDocument/completion", at(1, 0)))[0]);
  EXPECT_TRUE(has(words, "scene"));
  EXPECT_TRUE(has(words, "cast"));
  // A value: names in scope, stdlib models not imported, units.
  words = labels(s.send(s.request("textDocument/completion", at(5, 16)))[0]);
  EXPECT_TRUE(has(words, "aisle"));
  EXPECT_TRUE(has(words, "robot"));
  EXPECT_TRUE(has(words, "duck_large"));  // stdlib/cast/ducks.ctl, not imported
  EXPECT_TRUE(has(words, "deg"));
  // After `import "`: the stdlib's files.
  words = labels(s.send(s.request("textDocument/completion", at(0, 8)))[0]);
  EXPECT_TRUE(has(words, "stdlib/cast/robot.ctl"));
  EXPECT_TRUE(has(words, "stdlib/materials.ctl"));
}

TEST(LspServer, SemanticTokensAreRelativeAndTyped) {
  Session s;
  s.start();
  s.send(Session::notify("textDocument/didOpen",
                         openParams("track floor = bspline (0, 0) (1, 1)\npath x on floor {}\n")));
  auto got =
      s.send(s.request("textDocument/semanticTokens/full", {{"textDocument", {{"uri", kUri}}}}));
  // track(keyword) floor(variable) bspline(keyword); next line: path(keyword) x(keyword: no
  // such name) on(keyword) floor(variable).
  EXPECT_EQ(got[0]["result"]["data"],
            Json::parse("[0,0,5,0,0, 0,6,5,2,0, 0,8,7,0,0, 1,0,4,0,0, 0,5,1,0,0, 0,2,2,0,0,"
                        " 0,3,5,2,0]"));
}

}  // namespace
}  // namespace ctl::lsp

#include "lsp/server.h"

#include <fmt/format.h>

#include "base/utf8.h"
#include "compiler/syntax/format.h"
#include "compiler/syntax/parse.h"
#include "lsp/completion.h"
#include "lsp/hover.h"
#include "lsp/position.h"
#include "lsp/quick_fix.h"
#include "lsp/semantic_tokens.h"

namespace ctl::lsp {

namespace {

// JSON-RPC's and the protocol's error codes.
constexpr int kParseError = -32700;
constexpr int kInvalidRequest = -32600;
constexpr int kMethodNotFound = -32601;
constexpr int kInvalidParams = -32602;
constexpr int kServerNotInitialized = -32002;
constexpr int kRequestFailed = -32803;

// A request that cannot be answered: its error reply.
struct RequestError {
  int code;
  std::string message;
};

int lspSeverity(Severity s) {
  switch (s) {
    case Severity::Error:
      return 1;
    case Severity::Warning:
      return 2;
    case Severity::Note:
      return 3;
  }
  return 1;
}

// The protocol's SymbolKind for each kind of definition.
int symbolKind(const std::string& kind) {
  if (kind == "model") return 5;      // Class
  if (kind == "material") return 14;  // Constant
  if (kind == "set") return 3;        // Namespace
  if (kind == "track") return 8;      // Field
  if (kind == "light") return 24;     // Event
  return 19;                          // Object: cameras and cast members
}

Json lspLocation(const SourceRange& r) {
  return {{"uri", r.file ? pathToUri(r.file->path) : ""}, {"range", toLspRange(r)}};
}

}  // namespace

Json toLspDiagnostic(const Diagnostic& d) {
  Json j = {{"range", toLspRange(d.range)},
            {"severity", lspSeverity(d.severity)},
            {"source", "ctl"},
            {"message", d.message}};
  if (!d.code.empty()) j["code"] = d.code;
  if (!d.notes.empty()) {
    Json related = Json::array();
    for (const auto& n : d.notes)
      related.push_back(
          {{"location", lspLocation(n.range.valid() ? n.range : d.range)}, {"message", n.message}});
    j["relatedInformation"] = related;
  }
  return j;
}

Server::Server(Sink sink, ServerOptions options)
    : sink_(std::move(sink)), options_(std::move(options)), keywords_(keywordDocs()) {}

void Server::reply(const Json& id, Json result) {
  sink_({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
}

void Server::replyError(const Json& id, int code, const std::string& message) {
  sink_({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

void Server::badMessage(const std::string& why) {
  replyError(nullptr, kParseError, why);
}

void Server::handle(const Json& message) {
  if (!message.is_object() || !message.contains("method") || !message["method"].is_string()) {
    // A response to a request of ours (we send none), or not a message at all.
    if (message.is_object() && message.contains("id") && !message.contains("result") &&
        !message.contains("error"))
      replyError(message["id"], kInvalidRequest, "a request needs a \"method\"");
    return;
  }
  const std::string method = message["method"];
  const Json params = message.value("params", Json::object());
  if (message.contains("id")) {
    const Json& id = message["id"];
    try {
      request(method, params, id);
    } catch (const RequestError& e) {
      replyError(id, e.code, e.message);
    } catch (const Json::exception& e) {
      replyError(id, kInvalidParams, fmt::format("{}: bad params: {}", method, e.what()));
    }
    return;
  }
  try {
    notification(method, params);
  } catch (const Json::exception&) {
    // A notification gets no reply, even a malformed one (the protocol's rule).
  }
}

void Server::request(const std::string& method, const Json& params, const Json& id) {
  if (method == "initialize") {
    initialized_ = true;
    return reply(id, initializeResult());
  }
  if (!initialized_)
    throw RequestError{kServerNotInitialized, "the first request must be 'initialize'"};
  if (shutdown_) throw RequestError{kInvalidRequest, "the server is shutting down"};
  if (method == "shutdown") {
    shutdown_ = true;
    return reply(id, nullptr);
  }
  auto needDocument = [&]() -> Document& {
    Document* d = document(params);
    if (!d) throw RequestError{kInvalidParams, fmt::format("{}: the document is not open", method)};
    return *d;
  };
  if (method == "textDocument/hover") return reply(id, hover(needDocument(), params));
  if (method == "textDocument/definition") return reply(id, definition(needDocument(), params));
  if (method == "textDocument/references") return reply(id, references(needDocument(), params));
  if (method == "textDocument/documentSymbol") return reply(id, documentSymbols(needDocument()));
  if (method == "textDocument/formatting") return reply(id, formatting(needDocument()));
  if (method == "textDocument/completion") return reply(id, completion(needDocument(), params));
  if (method == "textDocument/semanticTokens/full") {
    Analysis* a = navigable(needDocument());
    std::vector<int> data;
    if (a && a->tree()) data = semanticTokens(*a->tree(), a->symbols);
    return reply(id, {{"data", data}});
  }
  if (method == "textDocument/codeAction") return reply(id, codeActions(needDocument(), params));
  throw RequestError{kMethodNotFound, fmt::format("'{}' is not a request ctl lsp answers", method)};
}

void Server::notification(const std::string& method, const Json& params) {
  if (method == "exit") {
    exited_ = true;
    return;
  }
  if (!initialized_ || shutdown_) return;
  if (method == "textDocument/didOpen") return open(params);
  if (method == "textDocument/didChange") return change(params);
  if (method == "textDocument/didClose") return close(params);
  // initialized, $/cancelRequest, didSave, workspace/didChangeConfiguration …: nothing to do.
}

Json Server::initializeResult() const {
  return {{"capabilities",
           {{"textDocumentSync", {{"openClose", true}, {"change", 1}}},  // full text
            {"hoverProvider", true},
            {"definitionProvider", true},
            {"referencesProvider", true},
            {"documentSymbolProvider", true},
            {"documentFormattingProvider", true},
            {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
            {"completionProvider", {{"triggerCharacters", {"\""}}}},
            {"semanticTokensProvider",
             {{"legend", {{"tokenTypes", semanticTokenTypes()}, {"tokenModifiers", Json::array()}}},
              {"full", true}}}}},
          {"serverInfo", {{"name", "ctl lsp"}}}};
}

Server::Document* Server::document(const Json& params) {
  auto it = documents_.find(params.at("textDocument").at("uri").get<std::string>());
  return it == documents_.end() ? nullptr : &it->second;
}

void Server::open(const Json& params) {
  const Json& td = params.at("textDocument");
  std::string uri = td.at("uri");
  Document& doc = documents_[uri];
  doc.uri = uri;
  doc.path = uriToPath(uri);
  doc.text = td.at("text").get<std::string>();
  doc.version = td.value("version", 0);
  keepForNavigation(doc);
  doc.due = Clock::now() + options_.debounce;
}

void Server::change(const Json& params) {
  Document* doc = document(params);
  if (!doc) return;
  // Full sync: the last change holds the whole text.
  const Json& changes = params.at("contentChanges");
  if (!changes.is_array() || changes.empty()) return;
  doc->text = changes.back().at("text").get<std::string>();
  doc->version = params.at("textDocument").value("version", doc->version);
  keepForNavigation(*doc);
  doc->due = Clock::now() + options_.debounce;
}

void Server::close(const Json& params) {
  Document* doc = document(params);
  if (!doc) return;
  auto clear = [&](const std::string& uri) {
    sink_({{"jsonrpc", "2.0"},
           {"method", "textDocument/publishDiagnostics"},
           {"params", {{"uri", uri}, {"diagnostics", Json::array()}}}});
  };
  clear(doc->uri);
  for (const auto& u : doc->importUris)
    if (!documents_.count(u) || u == doc->uri) clear(u);
  documents_.erase(doc->uri);
}

void Server::keepForNavigation(Document& doc) {
  if (doc.current && doc.current->parsed) doc.lastParsed = std::move(doc.current);
  doc.current.reset();
}

Analysis& Server::analysis(Document& doc) {
  if (!doc.current) {
    doc.current = analyze(doc.path, doc.text, options_.check);
    if (doc.current->parsed) doc.lastParsed.reset();
  }
  return *doc.current;
}

Analysis* Server::navigable(Document& doc) {
  Analysis& a = analysis(doc);
  if (a.parsed) return &a;
  return doc.lastParsed.get();
}

void Server::publish(Document& doc) {
  Analysis& a = analysis(doc);
  std::map<std::string, Json> byUri;  // the document's own, and each imported file's
  byUri[doc.uri] = Json::array();
  for (const auto& d : a.diags.all()) {
    std::string uri =
        !d.range.file || d.range.file == a.file() ? doc.uri : pathToUri(d.range.file->path);
    byUri[uri].push_back(toLspDiagnostic(d));
  }
  // Files imported before whose diagnostics are gone are cleared.
  for (const auto& u : doc.importUris) byUri.try_emplace(u, Json::array());
  doc.importUris.clear();
  for (auto& [uri, diags] : byUri) {
    // An imported file that is open itself publishes its own.
    if (uri != doc.uri && documents_.count(uri)) continue;
    if (uri != doc.uri && !diags.empty()) doc.importUris.insert(uri);
    Json params = {{"uri", uri}, {"diagnostics", std::move(diags)}};
    if (uri == doc.uri) params["version"] = doc.version;
    sink_({{"jsonrpc", "2.0"}, {"method", "textDocument/publishDiagnostics"}, {"params", params}});
  }
  doc.due.reset();
}

void Server::publishPending() {
  for (auto& [uri, doc] : documents_)
    if (doc.due) publish(doc);
}

std::optional<Server::Clock::time_point> Server::nextDeadline() const {
  std::optional<Clock::time_point> next;
  for (const auto& [uri, doc] : documents_)
    if (doc.due && (!next || *doc.due < *next)) next = doc.due;
  return next;
}

void Server::publishDue(Clock::time_point now) {
  for (auto& [uri, doc] : documents_)
    if (doc.due && *doc.due <= now) publish(doc);
}

Analysis* Server::cursor(Document& doc, const Json& params, int& line, int& col) {
  Analysis* a = navigable(doc);
  if (!a || !a->file()) return nullptr;
  toSourcePosition(*a->file(), positionFrom(params.at("position")), line, col);
  return a;
}

const Reference* Server::referenceAtCursor(Document& doc, const Json& params, Analysis*& a) {
  int line = 0, col = 0;
  a = cursor(doc, params, line, col);
  return a ? a->symbols.referenceAt(a->file(), line, col) : nullptr;
}

Json Server::hover(Document& doc, const Json& params) {
  int line = 0, col = 0;
  Analysis* a = cursor(doc, params, line, col);
  if (!a) return nullptr;
  auto h = hoverAt(*a, keywords_, line, col);
  if (!h) return nullptr;
  Json result = {{"contents", {{"kind", "markdown"}, {"value", h->markdown}}}};
  if (h->range.valid()) result["range"] = toLspRange(h->range);
  return result;
}

Json Server::definition(Document& doc, const Json& params) {
  Analysis* a = nullptr;
  const Reference* r = referenceAtCursor(doc, params, a);
  if (!r) return nullptr;
  const Symbol* sym = a->symbols.definitionOf(r->name);
  if (!sym) return nullptr;
  return lspLocation(sym->nameRange);
}

Json Server::references(Document& doc, const Json& params) {
  Analysis* a = nullptr;
  const Reference* r = referenceAtCursor(doc, params, a);
  if (!r) return nullptr;
  bool withDeclaration = params.value("context", Json::object()).value("includeDeclaration", true);
  Json out = Json::array();
  for (const auto& ref : a->symbols.references)
    if (ref.name == r->name && (withDeclaration || !ref.definition))
      out.push_back(lspLocation(ref.range));
  return out;
}

Json Server::documentSymbols(Document& doc) {
  Analysis* a = navigable(doc);
  Json out = Json::array();
  if (!a || !a->tree()) return out;
  auto symbol = [](const std::string& name, const std::string& detail, int kind,
                   const SourceRange& range, const SourceRange& selection) {
    return Json{{"name", name},
                {"detail", detail},
                {"kind", kind},
                {"range", toLspRange(range)},
                {"selectionRange", toLspRange(selection.valid() ? selection : range)}};
  };
  auto defined = [&](const ast::Stmt& st) -> const Symbol* {
    for (const auto& d : a->symbols.definitions)
      if (d.stmt == &st) return &d;
    return nullptr;
  };
  for (const auto& s : a->tree()->stmts) {
    if (const Symbol* d = defined(s)) {
      Json sym = symbol(d->name, d->kind, symbolKind(d->kind), s.range, d->nameRange);
      if (s.block) {  // a set's lights are its children in the outline
        Json children = Json::array();
        for (const auto& inner : s.block->stmts)
          if (const Symbol* l = defined(inner))
            children.push_back(
                symbol(l->name, l->kind, symbolKind(l->kind), inner.range, l->nameRange));
        if (!children.empty()) sym["children"] = std::move(children);
      }
      out.push_back(std::move(sym));
    } else if (s.head == "scene") {
      std::string title = !s.values.empty() && s.values[0].kind == ast::Value::Kind::String
                              ? fmt::format("scene \"{}\"", s.values[0].text)
                              : "scene";
      out.push_back(symbol(title, "scene", 2, s.range, s.headRange));
    } else if (s.head == "path" && !s.values.empty()) {
      out.push_back(symbol("path " + s.values[0].text, "path", 12, s.range, s.values[0].range));
    }
  }
  return out;
}

Json Server::completion(Document& doc, const Json& params) {
  if (!stdlib_) stdlib_ = readStdlibNames(stdlibRoot());
  SourceFile text(doc.path, doc.text);
  Position p = positionFrom(params.at("position"));
  int line = 0, col = 0;
  toSourcePosition(text, p, line, col);
  std::string_view lineText = text.line(line);
  size_t byte = 0;
  for (int c = 1; c < col && byte < lineText.size(); ++c) byte = base::utf8Next(lineText, byte);
  Json items = Json::array();
  for (const auto& item : completions(navigable(doc), keywords_, *stdlib_, doc.path,
                                      std::string(lineText.substr(0, byte)), line, col))
    items.push_back({{"label", item.label}, {"kind", item.kind}, {"detail", item.detail}});
  return {{"isIncomplete", false}, {"items", items}};
}

Json Server::codeActions(Document& doc, const Json& params) {
  Analysis& a = analysis(doc);
  Json out = Json::array();
  if (!a.file() || !a.tree()) return out;
  Position from = positionFrom(params.at("range").at("start"));
  Position to = positionFrom(params.at("range").at("end"));
  int l0 = 0, c0 = 0, l1 = 0, c1 = 0;
  toSourcePosition(*a.file(), from, l0, c0);
  toSourcePosition(*a.file(), to, l1, c1);
  auto before = [](int la, int ca, int lb, int cb) { return la < lb || (la == lb && ca <= cb); };
  for (const auto& d : a.diags.all()) {
    if (d.range.file != a.file() || !d.range.valid()) continue;
    // The diagnostic overlaps the range asked about.
    if (!before(d.range.line, d.range.col, l1, c1) ||
        !before(l0, c0, d.range.endLine, d.range.endCol))
      continue;
    for (const auto& fix : quickFixes(d, *a.file(), *a.tree())) {
      Json edit = {{"range", toLspRange(fix.edit.range)}, {"newText", fix.edit.newText}};
      out.push_back({{"title", fix.title},
                     {"kind", "quickfix"},
                     {"diagnostics", Json::array({toLspDiagnostic(d)})},
                     {"isPreferred", true},
                     {"edit", {{"changes", {{doc.uri, Json::array({edit})}}}}}});
    }
  }
  return out;
}

Json Server::formatting(Document& doc) {
  SourceFile file(doc.path, doc.text);
  Diagnostics diags;
  ast::File tree = parse(file, diags);
  if (diags.hasErrors()) {
    const Diagnostic& d = diags.all().front();
    // As `ctl fmt` does: never rewrite a file that does not parse.
    throw RequestError{kRequestFailed, fmt::format("not formatted: {}:{}:{}: {}", doc.path,
                                                   d.range.line, d.range.col, d.message)};
  }
  std::string formatted = format(tree);
  if (formatted == doc.text) return Json::array();
  int lastLine = file.lineCount();  // 1-based
  // The whole text replaced: the end is one past the last line's last character.
  std::string_view last = file.line(lastLine);
  Json end = {{"line", lastLine - 1},
              {"character", utf16Column(last, int(base::utf8CodePoints(last)) + 1)}};
  return Json::array({{{"range", {{"start", {{"line", 0}, {"character", 0}}}, {"end", end}}},
                       {"newText", formatted}}});
}

}  // namespace ctl::lsp

// The language server's state and its answers: the protocol's lifecycle
// (initialize, shutdown, exit), the open documents (full sync) and the requests,
// each answered from the compiler's own front end (lsp/analysis.h). It reads no
// stream itself: handle() takes one decoded message and sends replies and
// notifications to the sink, so tests drive it with recorded messages and the
// stdio loop (lsp/stdio_loop.h) with the editor's.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "compiler/sema/check.h"
#include "lsp/analysis.h"
#include "lsp/completion.h"
#include "lsp/json_rpc.h"
#include "lsp/keyword_docs.h"

namespace ctl::lsp {

struct ServerOptions {
  CheckOptions check;  // -I folders, as `ctl check` takes them
  // Diagnostics are published once the document has been quiet this long (the stdio
  // loop waits; tests call publishPending()).
  std::chrono::milliseconds debounce{150};
};

class Server {
 public:
  using Sink = std::function<void(const Json&)>;
  using Clock = std::chrono::steady_clock;

  Server(Sink sink, ServerOptions options = {});

  // One message from the client: a request (answered on the sink) or a notification.
  void handle(const Json& message);
  // A message the framing could not decode: answered as a parse error.
  void badMessage(const std::string& why);

  // Publishes the diagnostics of every changed document now.
  void publishPending();
  // When the next debounced publication is due, if one is waiting.
  std::optional<Clock::time_point> nextDeadline() const;
  // Publishes those whose quiet time is over at `now`.
  void publishDue(Clock::time_point now);

  bool exited() const { return exited_; }
  // 0 after shutdown then exit, 1 for an exit without shutdown (the protocol's rule).
  int exitCode() const { return shutdown_ ? 0 : 1; }

 private:
  struct Document {
    std::string uri, path, text;
    int version = 0;
    std::unique_ptr<Analysis> current;     // of `text`, when up to date
    std::unique_ptr<Analysis> lastParsed;  // the last analysis that parsed, for navigation
    std::optional<Clock::time_point> due;  // diagnostics to publish at
    std::set<std::string> importUris;      // imported files this document published to
  };

  void request(const std::string& method, const Json& params, const Json& id);
  void notification(const std::string& method, const Json& params);
  void reply(const Json& id, Json result);
  void replyError(const Json& id, int code, const std::string& message);

  Json initializeResult() const;
  void open(const Json& params);
  void change(const Json& params);
  void close(const Json& params);
  Document* document(const Json& params);
  // The text changes: its analysis, if it parsed, is kept to navigate by until one parses again.
  void keepForNavigation(Document& doc);
  // The document's analysis, checked now if the text changed since.
  Analysis& analysis(Document& doc);
  // The analysis to navigate: the current one if it parsed, else the last that did.
  Analysis* navigable(Document& doc);
  void publish(Document& doc);

  // The request's cursor ("position") in the compiler's line and column, with the
  // document's analysis; nullptr when there is none to navigate.
  Analysis* cursor(Document& doc, const Json& params, int& line, int& col);
  // The name under the request's cursor (what definition and references look up), and its
  // analysis in `a`; nullptr when the cursor is on no name.
  const Reference* referenceAtCursor(Document& doc, const Json& params, Analysis*& a);
  Json hover(Document& doc, const Json& params);
  Json definition(Document& doc, const Json& params);
  Json references(Document& doc, const Json& params);
  Json documentSymbols(Document& doc);
  Json formatting(Document& doc);
  Json codeActions(Document& doc, const Json& params);
  Json completion(Document& doc, const Json& params);

  Sink sink_;
  ServerOptions options_;
  std::vector<KeywordDoc> keywords_;
  std::optional<StdlibNames> stdlib_;          // read at the first completion
  std::map<std::string, Document> documents_;  // by URI
  bool initialized_ = false, shutdown_ = false, exited_ = false;
};

// A compiler diagnostic as the protocol's Diagnostic: the range exactly as `ctl check`
// reports it, severity, code, source "ctl", and each note as related information
// (a note without a place points at the diagnostic's own range).
Json toLspDiagnostic(const Diagnostic& d);

}  // namespace ctl::lsp

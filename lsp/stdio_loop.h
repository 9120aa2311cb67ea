// `ctl lsp`'s main loop: messages from a file descriptor (the editor's pipe) to the
// server, its replies framed to another; diagnostics are published once a document has
// been quiet for the debounce time, so a burst of keystrokes is checked once.
#pragma once

#include "lsp/server.h"

namespace ctl::lsp {

// Serves until `exit` or the end of the input; returns the exit code (0 after a
// shutdown request, else 1).
int serve(int in, int out, const ServerOptions& options);

}  // namespace ctl::lsp

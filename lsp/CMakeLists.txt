# The language server (`ctl lsp`): JSON-RPC framing, open documents and the protocol's
# requests, answered by the compiler's own front end and planner.
ctl_library(ctl_lsp
  SOURCES
    analysis.cpp
    completion.cpp
    hover.cpp
    json_rpc.cpp
    keyword_docs.cpp
    position.cpp
    quick_fix.cpp
    semantic_tokens.cpp
    server.cpp
    stdio_loop.cpp
    symbol_index.cpp
  PUBLIC ctl_plan nlohmann_json::nlohmann_json fmt::fmt)

ctl_test(ctl_lsp_test
  SOURCES
    json_rpc_test.cpp
    position_test.cpp
    server_test.cpp
    stdio_loop_test.cpp
  LINKS ctl_lsp)

# The editor test: headless Neovim's LSP client drives `ctl lsp` (lsp/nvim/run.sh; skipped
# without nvim).
add_test(NAME LspNeovim COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/nvim/run.sh $<TARGET_FILE:ctl>
                                   ${CMAKE_SOURCE_DIR})
set_tests_properties(LspNeovim PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)

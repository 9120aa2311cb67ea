# Syntax: source text, the parser (generated from grammar/Ctl.g4), the AST, diagnostics, fmt.
ctl_library(ctl_syntax
  SOURCES
    ast_equal.cpp
    diagnostic_codes.cpp
    diagnostics.cpp
    format.cpp
    parse.cpp
    source.cpp
    spelling.cpp
  PUBLIC ctl_base fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE ctl_grammar TBB::tbb)

ctl_test(ctl_syntax_test
  SOURCES
    diagnostic_codes_test.cpp
    format_test.cpp
    parse_robustness_test.cpp
  LINKS ctl_syntax TBB::tbb)

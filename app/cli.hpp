#pragma once
// The `vgas` command line: the options before a command, the commands (app/command_registry.cpp),
// the parse and the dispatch to the one command CLI11 selected. Exit codes: 0 success, 2 bad input,
// 1 runtime failure. app/main.cpp and fuzz/fuzz_cli_argv.cpp call it.

namespace vgas::cli {

int run_vgas(int argc, char** argv);

}  // namespace vgas::cli

#pragma once
// What both programs do with a command line: parse it and run, and turn what that throws into
// the exit: CLI11's help and version as CLI11 prints them (exit 0), CLI11's parse errors and
// every other error as one line "<program>: error: ..." (exit 2 and 1).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

namespace tpms {

template <class Run>
int run_command_line(CLI::App& app, int argc, char** argv, const char* program, Run&& run) {
  try {
    app.parse(argc, argv);
    return run();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see %s --help)\n", program, e.what(), program);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace tpms

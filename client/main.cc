// floorwatch: the command-line program — simulate data, detect, benchmark,
// train, evaluate, and talk to a floorwatch-server.
#include <clocale>
#include <iostream>

#include "client/commands.h"
#include "core/common/allocator.h"
#include "core/common/version.h"

int main(int argc, char** argv) {
  std::setlocale(LC_NUMERIC, "C");
  floorwatch::KeepFreedMemoryForReuse();
  CLI::App app{"floorwatch: fallen-person detection from a robot's depth sensor"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("floorwatch ") + FLOORWATCH_VERSION + " (" +
                                       floorwatch::GitRevision() + ")");
  int exit_code = 0;
  floorwatch::cli::RegisterInfoCommand(app, &exit_code);
  floorwatch::cli::RegisterSimCommand(app, &exit_code);
  floorwatch::cli::RegisterDetectCommand(app, &exit_code);
  floorwatch::cli::RegisterBenchCommand(app, &exit_code);
  floorwatch::cli::RegisterTrainCommand(app, &exit_code);
  floorwatch::cli::RegisterEvalCommand(app, &exit_code);
  floorwatch::cli::RegisterServiceCommands(app, &exit_code);
  floorwatch::cli::RegisterFuseCommand(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error (an unknown flag, a
    // missing argument, a value out of range) exits 2 with CLI11's message,
    // not CLI11's own codes (105, 106, 109, ...).
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}

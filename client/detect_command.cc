// floorwatch detect: placeholder until its issue lands.
#include <iostream>

#include "client/commands.h"

namespace floorwatch::cli {

void RegisterDetectCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("detect", "(not built yet)");
  sub->allow_extras();
  sub->callback([exit_code] {
    std::cerr << "floorwatch detect: not available in this build yet\n";
    *exit_code = 2;
  });
}

}  // namespace floorwatch::cli

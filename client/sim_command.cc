// floorwatch sim: placeholder until its issue lands.
#include <iostream>

#include "client/commands.h"

namespace floorwatch::cli {

void RegisterSimCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("sim", "(not built yet)");
  sub->allow_extras();
  sub->callback([exit_code] {
    std::cerr << "floorwatch sim: not available in this build yet\n";
    *exit_code = 2;
  });
}

}  // namespace floorwatch::cli

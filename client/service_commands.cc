// floorwatch stream/watch/status: placeholder until the service lands.
#include <iostream>

#include "client/commands.h"

namespace floorwatch::cli {

void RegisterServiceCommands(CLI::App& app, int* exit_code) {
  for (const char* name : {"stream", "watch", "status"}) {
    auto* sub = app.add_subcommand(name, "(not built yet)");
    sub->allow_extras();
    sub->callback([exit_code, name] {
      std::cerr << "floorwatch " << name << ": not available in this build yet\n";
      *exit_code = 2;
    });
  }
}

}  // namespace floorwatch::cli

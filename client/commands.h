// The subcommands of the `floorwatch` program. Each Register* function adds
// its subcommand (options and callback) to the application; the callback
// sets *exit_code.
#ifndef FLOORWATCH_CLIENT_COMMANDS_H_
#define FLOORWATCH_CLIENT_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace floorwatch::cli {

void RegisterInfoCommand(CLI::App& app, int* exit_code);    // info_command.cc
void RegisterSimCommand(CLI::App& app, int* exit_code);     // sim_command.cc
void RegisterDetectCommand(CLI::App& app, int* exit_code);  // detect_command.cc
void RegisterBenchCommand(CLI::App& app, int* exit_code);   // bench_command.cc
void RegisterTrainCommand(CLI::App& app, int* exit_code);   // train_command.cc
void RegisterEvalCommand(CLI::App& app, int* exit_code);    // eval_command.cc
void RegisterServiceCommands(CLI::App& app, int* exit_code);  // stream/watch/status/resolve/loadtest
void RegisterFuseCommand(CLI::App& app, int* exit_code);    // fuse_command.cc

}  // namespace floorwatch::cli

#endif  // FLOORWATCH_CLIENT_COMMANDS_H_

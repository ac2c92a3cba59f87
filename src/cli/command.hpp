// SPDX-License-Identifier: MIT
// Subcommand registry: every src/cli/cmd_<name>.cpp registers one subcommand with a
// static CommandRegistrar, so main.cpp never needs editing when a command is added.
#pragma once
#include "io/atomic_file.hpp"

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sliverkit::cli {

/// Bad input (io/atomic_file.hpp): main() prints "sliverkit: error: <what>", exit code 2.
using io::InputError;
using io::write_file_atomically;

/// setup(sub) declares the subcommand's options on `sub` and returns the action that
/// runs after parsing; the action's return value is the process exit code.
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandSpec {
  std::string name;
  std::string summary;
  CommandSetup setup;
};

std::vector<CommandSpec>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string summary, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(summary), std::move(setup)});
  }
};

/// The usual subcommand: its options are the fields of one struct O (one per process), which
/// `declare(sub, o)` binds on `sub`; after parsing, `run(o)` is the command, its return value
/// the exit code.  (claims and run, whose actions also ask which options were given, register
/// with a CommandRegistrar of their own.)
template <class O>
struct OptionsCommand : CommandRegistrar {
  OptionsCommand(std::string name, std::string summary, void (*declare)(CLI::App&, O&), int (*run)(const O&))
      : CommandRegistrar(std::move(name), std::move(summary), [declare, run](CLI::App& sub) -> std::function<int()> {
          auto o = std::make_shared<O>();
          declare(sub, *o);
          return [o, run] { return run(*o); };
        }) {}
};

}  // namespace sliverkit::cli

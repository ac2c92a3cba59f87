// SPDX-License-Identifier: MIT
// Subcommand registry: every src/cli/cmd_<name>.cpp registers one subcommand with a
// static CommandRegistrar, so main.cpp never needs editing when a command is added.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sliverkit::cli {

/// Thrown for any bad input (malformed file, NaN, degenerate geometry, parameter out of
/// range).  main() prints "sliverkit: error: <what>" on one line and exits with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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

/// Writes `content` to `path` atomically: a temporary beside it, then rename, so a failed
/// run never leaves a half-written file.  Throws InputError if the directory is unwritable.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace sliverkit::cli

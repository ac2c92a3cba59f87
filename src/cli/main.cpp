// SPDX-License-Identifier: MIT
// The `sliverkit` command: dispatches to the registered subcommands (command.hpp).
#include "sliverkit_revision.h"
#include "cli/command.hpp"
#include "constants/parameters.hpp"
#include "resources/memory_budget.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <new>

namespace sliverkit::cli {

std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

}  // namespace sliverkit::cli

int main(int argc, char** argv) {
  using namespace sliverkit::cli;
  CLI::App app{"sliverkit: exact-arithmetic verification kit for sliver exudation "
               "(Cheng, Dey, Edelsbrunner, Facello, Teng; Edelsbrunner, Guoy)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("sliverkit 0.1 (") + SLIVERKIT_GIT_REVISION + ", code " +
                                             SLIVERKIT_CODE_REVISION + ")");
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  // Every command runs under a memory budget (resources/memory_budget.hpp, issue 18).
  std::string memory_budget = "75%";
  for (auto& spec : registry) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.summary);
    actions.emplace_back(sub, spec.setup(*sub));
    sub->add_option("--memory-budget", memory_budget,
                    "stop with an error (exit 4) before the run needs more memory: a size (2G, 512M), a "
                    "percentage of physical memory, or none")
        ->capture_default_str();
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sliverkit: error: " << e.what() << "\n";
    return 2;
  }
  try {
    const std::uint64_t budget = sliverkit::resources::parse_memory_budget(memory_budget);
    sliverkit::resources::set_memory_budget(
        budget, "--memory-budget " + memory_budget +
                    (memory_budget.back() == '%'
                         ? " of " + sliverkit::resources::format_bytes(sliverkit::resources::physical_memory_bytes())
                         : std::string()));
  } catch (const sliverkit::resources::MemoryBudgetSyntaxError& e) {
    std::cerr << "sliverkit: error: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const sliverkit::resources::MemoryBudgetExceeded& e) {  // before InputError: not bad input
    std::cerr << "sliverkit: error: " << e.what() << "\n";
    return 4;
  } catch (const std::bad_alloc&) {  // the backstop above the budget refused an allocation
    std::cerr << "sliverkit: error: memory budget: an allocation was refused under the budget of "
              << sliverkit::resources::format_bytes(sliverkit::resources::memory_budget())
              << " (--memory-budget); give a smaller input or a larger budget\n";
    return 4;
  } catch (const InputError& e) {
    std::cerr << "sliverkit: error: " << e.what() << "\n";
    return 2;
  } catch (const sliverkit::constants::ParameterError& e) {  // a parameter out of range is bad input
    std::cerr << "sliverkit: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sliverkit: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

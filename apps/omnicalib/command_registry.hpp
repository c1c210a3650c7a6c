// SPDX-License-Identifier: Apache-2.0
// Registry of omnicalib subcommands. A subcommand file defines a static CommandRegistration:
//
//   static int run(const MyOptions&);
//   static void setup(CLI::App& app) { auto* sub = app.add_subcommand(...); ... }
//   static const omnicalib::CommandRegistration reg{"name", &setup};
//
// setup() adds the subcommand to the app and installs its callback; the callback reports
// failure by throwing omnicalib::CliError (see cli_common.hpp).
//
// A nested subcommand ("omnicalib simulate render") names its parent:
//   static const omnicalib::CommandRegistration reg{"render", &setup, "simulate"};
// setup() then receives the parent's CLI::App; main() creates the parent group when no
// file registers it, so the order of static initialisation does not matter.
#ifndef OMNICALIB_COMMAND_REGISTRY_HPP
#define OMNICALIB_COMMAND_REGISTRY_HPP

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace omnicalib {

struct CommandEntry {
    std::string name;
    std::function<void(CLI::App&)> setup;
    std::string parent;  //!< empty for a top-level subcommand
};

std::vector<CommandEntry>& commandRegistry();

struct CommandRegistration {
    CommandRegistration(const std::string& name, std::function<void(CLI::App&)> setup,
                        const std::string& parent = "") {
        commandRegistry().push_back({name, std::move(setup), parent});
    }
};

}  // namespace omnicalib

#endif

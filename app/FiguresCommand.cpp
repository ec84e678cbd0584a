// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/FiguresCommand.h"

#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace dtf::app {

std::function<int()> addFiguresCommand(CLI::App& app, int argc, char** argv) {
    CLI::App* cmd =
        app.add_subcommand("figures", "The figures of an experiment, without a display (PNG, PDF, SVG, CSV)");
    // Everything after "figures" goes to dtf-figures unparsed: it owns the options and their help.
    cmd->allow_extras();
    cmd->set_help_flag();
    return [argc, argv]() -> int {
        std::vector<std::string> args = {"dtf figures"};
        bool after = false;
        for (int i = 1; i < argc; ++i) {
            if (after) {
                args.emplace_back(argv[i]);
            } else if (std::string(argv[i]) == "figures") {
                after = true;
            }
        }
        std::error_code ec;
        const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
        const std::filesystem::path program = self.parent_path() / "dtf-figures";
        if (ec || !std::filesystem::exists(program)) {
            std::cerr << "dtf figures: " << program.string()
                      << " not found: it is built with dtf (cmake --build, target dtf-figures)\n";
            return 1;
        }
        std::vector<char*> pointers;
        for (std::string& a : args) {
            pointers.push_back(a.data());
        }
        pointers.push_back(nullptr);
        ::execv(program.c_str(), pointers.data());
        std::cerr << "dtf figures: cannot run " << program.string() << "\n";
        return 1;
    };
}

} // namespace dtf::app

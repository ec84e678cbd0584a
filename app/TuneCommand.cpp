// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/TuneCommand.h"

#include "core/tuning/TuningRun.h"

#include <iostream>
#include <memory>

namespace dtf::app {

std::function<int()> addTuneCommand(CLI::App& dtf) {
    auto o = std::make_shared<core::TuningRun::Options>();
    CLI::App* cmd =
        dtf.add_subcommand("tune", "Iterated F-race on an irace scenario: the same parameter file, target "
                                   "runner and instances as irace, the final elites printed as irace does");
    cmd->add_option("--scenario", o->scenario, "The irace scenario file")->required();
    cmd->add_option("--log", o->log,
                    "The experiment log (default dtf-tune.log in execDir); also the checkpoint");
    cmd->add_flag("--resume", o->resume, "Continue the run whose log is given (after a kill or a stop)");
    cmd->add_option("--parallel", o->parallel, "Target runs at a time (default: the scenario's parallel)")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--seed", o->seed, "Seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
    cmd->add_flag("--json", o->json, "Print the final elites as JSON");
    cmd->add_flag("--quiet", o->quiet, "No progress lines on standard error");
    cmd->add_flag("--ignore-unsupported", o->ignoreUnsupported,
                  "Run even when the scenario sets irace options dtf does not support (each is named in a "
                  "warning); without it such a scenario is refused");
    return [o]() -> int { return core::TuningRun(*o).run(std::cout, std::cerr); };
}

} // namespace dtf::app

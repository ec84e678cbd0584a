// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// dtf: the command-line front of DTF Studio. Exit status 0 on success, 2 on bad input, 1 otherwise.
#include "app/Cluster.h"
#include "app/DesignCommand.h"
#include "app/ExperimentCommand.h"
#include "app/FiguresCommand.h"
#include "app/FsmCommand.h"
#include "app/MissionCommand.h"
#include "app/ReportCommand.h"
#include "app/SimulateCommand.h"
#include "app/TuneCommand.h"
#include "core/Version.h"
#include "sim/SimulatorModel.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    // Under mpirun every rank starts here; all but rank 0 only simulate (see app/Cluster.h).
    dtf::app::Cluster cluster(argc, argv);
    if (cluster.isWorker()) {
        return cluster.serve();
    }
    CLI::App dtf{"DTF Studio command line: design robot swarms from demonstrations", "dtf"};
    dtf.set_version_flag("--version", std::string("dtf ") + std::string(dtf::core::programVersion()) +
                                          " (commit " + std::string(dtf::core::programCommit()) +
                                          ", simulator model " + std::to_string(dtf::sim::kSimulatorModel) +
                                          ")");
    dtf.require_subcommand(1);
    const auto simulate = dtf::app::addSimulateCommand(dtf);
    const auto fsm = dtf::app::addFsmCommand(dtf);
    const auto mission = dtf::app::addMissionCommand(dtf);
    const auto evaluate = dtf::app::addEvaluateCommand(dtf);
    const auto tune = dtf::app::addTuneCommand(dtf);
    const auto design = dtf::app::addDesignCommand(dtf);
    const auto experiment = dtf::app::addExperimentCommand(dtf);
    const auto figures = dtf::app::addFiguresCommand(dtf, argc, argv);
    const auto report = dtf::app::addReportCommand(dtf);

    const std::vector<std::string> arguments = dtf::app::protectFsmArguments(argc, argv);
    std::vector<char*> pointers;
    for (const std::string& a : arguments) {
        pointers.push_back(const_cast<char*>(a.c_str()));
    }
    try {
        dtf.parse(static_cast<int>(pointers.size()), pointers.data());
    } catch (const CLI::CallForHelp& e) {
        return dtf.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return dtf.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return dtf.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line naming the problem; scripts rely on status 2 for bad input.
        std::cerr << "dtf: " << e.what() << " (see dtf --help)\n";
        return 2;
    }
    try {
        if (dtf.got_subcommand("simulate")) {
            return simulate();
        }
        if (dtf.got_subcommand("fsm")) {
            return fsm();
        }
        if (dtf.got_subcommand("mission")) {
            return mission();
        }
        if (dtf.got_subcommand("evaluate")) {
            return evaluate();
        }
        if (dtf.got_subcommand("tune")) {
            return tune();
        }
        if (dtf.got_subcommand("design")) {
            return design();
        }
        if (dtf.got_subcommand("experiment")) {
            return experiment();
        }
        if (dtf.got_subcommand("figures")) {
            return figures();
        }
        if (dtf.got_subcommand("report")) {
            return report();
        }
    } catch (const std::exception& e) {
        std::cerr << "dtf: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

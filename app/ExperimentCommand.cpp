// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/ExperimentCommand.h"

#include "app/Cluster.h"
#include "app/SlotReport.h"
#include "app/TerminalProgress.h"
#include "core/design/DesignMethod.h"
#include "core/design/RunFolder.h"
#include "core/experiment/ExperimentArchive.h"
#include "core/experiment/ExperimentProtocol.h"
#include "core/experiment/ExperimentReport.h"
#include "core/mission/MissionFile.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace dtf::app {

namespace {
struct ExperimentOptions {
    std::string protocol;
    std::vector<std::string> missions;
    int designs = 0;
    std::vector<std::string> methods;
    std::string missionsDir;
    int threads = 0;
    int maxDesigns = 0;
    std::string out;
    bool warmStart = false;
    bool quiet = false;
    bool report = false;
    std::string archive;
    std::string restore;
    long long budget = 0;
};

/// The bundled missions: missions/ in the working folder (a checkout), else the source tree's.
std::string defaultMissionsDir() {
    if (std::filesystem::exists("missions/AB.json")) {
        return "missions";
    }
    return DTF_BUNDLED_MISSIONS;
}

/// The tables of what is finished, and the warnings of reading it.
void printTables(const core::ResultsTable& results) {
    for (const std::string& w : results.warnings()) {
        std::cerr << "dtf experiment: warning: " << w << "\n";
    }
    const core::ExperimentReport report(results);
    std::cout << report.medianTable() << "\n" << report.costTable();
}

/// --archive and --restore: the experiment's finished designs kept in a folder, or put back from it.
int archiveOrRestore(const ExperimentOptions& o) {
    try {
        if (!o.archive.empty()) {
            const int n = core::ExperimentArchive::save(o.out, o.archive, o.missionsDir);
            std::cerr << "dtf experiment: kept " << n << " more finished designs of " << o.out << " in "
                      << o.archive << "\n";
        } else {
            const std::string missions = o.missionsDir.empty() ? defaultMissionsDir() : o.missionsDir;
            const int n = core::ExperimentArchive::restore(o.restore, o.out, missions);
            std::cerr << "dtf experiment: restored " << n << " finished designs from " << o.restore
                      << " into " << o.out << "\n";
        }
        return 0;
    } catch (const std::invalid_argument& e) {
        std::cerr << "dtf experiment: " << e.what() << "\n";
        return 2;
    } catch (const std::runtime_error& e) {
        std::cerr << "dtf experiment: " << e.what() << "\n";
        return 1;
    }
}

int experiment(const ExperimentOptions& o) {
    using namespace core;
    if (!o.archive.empty() || !o.restore.empty()) {
        return archiveOrRestore(o);
    }
    if (o.protocol.empty()) {
        std::cerr << "dtf experiment: --protocol is required (paper, quick or smoke), except with --archive "
                     "or --restore\n";
        return 2;
    }
    std::optional<ProtocolPreset> preset = ProtocolPreset::named(o.protocol);
    if (!preset) {
        std::cerr << "dtf experiment: --protocol: unknown protocol \"" << o.protocol
                  << "\" (known: paper, quick, smoke)\n";
        return 2;
    }
    if (!o.missions.empty()) {
        preset->missions = o.missions;
    }
    preset->warmStart = o.warmStart;
    if (o.designs > 0) {
        preset->designs = o.designs;
    }
    if (o.budget > 0) { // another race budget at the protocol's shape: how the methods scale with budget
        preset->budget.experimentsPerRace = o.budget;
    }
    if (!o.methods.empty()) {
        preset->methods.clear();
        for (const std::string& m : o.methods) {
            const auto method = core::methodFromKey(m);
            if (!method) {
                std::cerr << "dtf experiment: --methods: unknown method \"" << m
                          << "\" (known: mo, 2so, 2so-seq, mo-rank, manual)\n";
                return 2;
            }
            preset->methods.push_back(*method);
        }
    }
    const std::string missionsDir = o.missionsDir.empty() ? defaultMissionsDir() : o.missionsDir;
    std::unique_ptr<ExperimentProtocol> protocol;
    try {
        protocol = std::make_unique<ExperimentProtocol>(*preset, missionsDir, o.out);
    } catch (const std::invalid_argument& e) {
        std::cerr << "dtf experiment: " << e.what() << "\n";
        return 2;
    }
    // Of this command's designs, how many are finished, and the folder's others (of missions or seeds it
    // did not ask for) apart: the tables print every finished design in the folder.
    const auto done = [&](const ResultsTable& results) {
        const std::size_t mine = static_cast<std::size_t>(
            std::count_if(protocol->entries().begin(), protocol->entries().end(),
                          [](const auto& e) { return core::RunFolder(e.folder).finished(); }));
        std::string s = "# " + std::to_string(mine) + " of " + std::to_string(protocol->entries().size()) +
                        " designs done";
        if (results.designs().size() > mine) {
            s += " (and " + std::to_string(results.designs().size() - mine) +
                 " other finished designs in the folder, in the tables)";
        }
        return s;
    };
    if (o.report) { // what is finished so far, writing nothing; a run working on the folder goes on
        const ResultsTable results = ExperimentProtocol::results(o.out, missionsDir);
        printTables(results);
        std::cout << done(results) << "\n";
        return 0;
    }
    protocol->setThreads(o.threads);
    protocol->setMaxDesigns(o.maxDesigns);
    if (Cluster* c = Cluster::current()) {
        protocol->setPool(c->pool(o.threads));
    }
    std::unique_ptr<TerminalProgress> line;
    protocol->onDesignStart([&](const core::ExperimentEntry& e, int index, int count) {
        line.reset();
        if (!o.quiet) {
            std::cerr << "# design " << index << " of " << count << ": " << core::methodLabel(e.method)
                      << " on " << e.mission << ", design " << e.design << " -> " << e.folder << "\n";
            line = std::make_unique<TerminalProgress>("  ");
        }
    });
    if (!o.quiet) {
        protocol->onProgress([&](const core::DesignProgress& p) {
            if (line) {
                line->show(p);
            }
        });
    }
    StopOnSignal stop(Cluster::current());
    protocol->setStopToken(stop.token());
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = processCpuSeconds();
    bool complete = false;
    try {
        complete = protocol->run();
    } catch (const core::MissionFileError& e) {
        std::cerr << "dtf experiment: " << e.what() << "\n";
        return 2;
    } catch (const core::DesignSettingsError& e) {
        std::cerr << "dtf experiment: " << e.what() << "\n";
        return 2;
    } catch (const core::RunFolderError& e) {
        std::cerr << "dtf experiment: " << e.what() << "\n";
        return 2;
    } catch (const std::invalid_argument& e) {
        std::cerr << "dtf experiment: " << e.what() << "\n";
        return 2;
    } catch (const std::runtime_error& e) {
        std::cerr << "dtf experiment: " << e.what() << "; the same command continues it\n";
        return 1;
    }
    line.reset();
    const ResultsTable results = ExperimentProtocol::results(o.out, missionsDir);
    printTables(results);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << done(results) << "; " << base::formatDuration(seconds) << " this run; results in " << o.out
              << "/results.json and " << o.out << "/results.csv\n";
    if (protocol->usage().slotCount > 0 && protocol->usage().wallSeconds > 0.0) {
        std::cout << slotReport(protocol->usage(), processCpuSeconds() - cpuStart, seconds) << "\n";
    }
    if (!complete) {
        std::cerr << "dtf experiment: stopped; the same command continues it\n";
        return 130;
    }
    return 0;
}
} // namespace

std::function<int()> addExperimentCommand(CLI::App& dtf) {
    auto o = std::make_shared<ExperimentOptions>();
    CLI::App* cmd = dtf.add_subcommand(
        "experiment", "The paper's experimental protocol: missions x methods x designs, each in its own run "
                      "folder; rerun the same command to continue after a kill");
    cmd->add_option("--protocol", o->protocol,
                    "paper (12 missions x 10 designs, 15 iterations of 100,000 experiments), quick (a few "
                    "hours on 2 cores) or smoke (a few minutes); not needed with --archive or --restore");
    cmd->add_option("--missions", o->missions, "Missions to run, e.g. AB,CD,DE (default: all twelve)")
        ->delimiter(',');
    cmd->add_option("--designs", o->designs, "Designs per mission and method (default: the protocol's)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--budget", o->budget,
                    "Experiments per race instead of the protocol's (the rest of its budget as it is)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--methods", o->methods, "Methods (default mo,2so,manual; also 2so-seq, mo-rank)")
        ->delimiter(',');
    cmd->add_option("--missions-dir", o->missionsDir,
                    "Where the mission files and baseline/ are (default: the bundled missions)");
    cmd->add_option("--threads", o->threads,
                    "Simulations at a time (default: every core); under mpirun, per worker rank")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--max-designs", o->maxDesigns,
                    "Designs open at once, side by side over the simulation slots (default: one more than "
                    "the slots, so that none is idle)")
        ->check(CLI::Range(1, 1 << 20));
    cmd->add_option("--out", o->out, "The experiment folder (created; rerun to continue)")->required();
    cmd->add_flag(
        "--warm-start", o->warmStart,
        std::string("Every racing method's designs warm-started (dtf design --warm-start); off, the "
                    "methods race as the paper's irace did") +
            (core::recommendedMethod().warmStart
                 ? ", so the recommended method (" +
                       std::string(core::methodKey(core::recommendedMethod().method)) +
                       " warm-started) takes an experiment folder of its own, joined to the others "
                       "by dtf report"
                 : ""));
    cmd->add_flag("--report", o->report,
                  "Print the median table of the designs finished so far and exit, running nothing");
    auto* archive =
        cmd->add_option("--archive", o->archive,
                        "Keep the finished designs of --out in this folder, without their race logs "
                        "(small enough to commit), and exit");
    cmd->add_option("--restore", o->restore,
                    "Put the designs kept in this folder (--archive) back into --out, and exit; the same "
                    "command then continues the experiment")
        ->excludes(archive);
    cmd->add_flag("--quiet", o->quiet, "No progress on standard error");
    return [o]() -> int { return experiment(*o); };
}

} // namespace dtf::app

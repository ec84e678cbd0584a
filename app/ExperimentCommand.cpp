// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/ExperimentCommand.h"

#include "app/Cluster.h"
#include "app/TerminalProgress.h"
#include "core/experiment/ExperimentProtocol.h"
#include "core/mission/MissionFile.h"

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
    std::string out;
    bool warmStart = false;
    bool quiet = false;
    bool report = false;
};

/// The bundled missions: missions/ in the working folder (a checkout), else the source tree's.
std::string defaultMissionsDir() {
    if (std::filesystem::exists("missions/AB.json")) {
        return "missions";
    }
    return DTF_BUNDLED_MISSIONS;
}

int experiment(const ExperimentOptions& o) {
    using namespace core;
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
    if (o.report) { // what is finished so far; a run still working on the folder goes on undisturbed
        const nlohmann::json results = ExperimentProtocol::collect(o.out);
        std::cout << ExperimentProtocol::medianTable(results) << "\n"
                  << ExperimentProtocol::costTable(results, o.out);
        std::cout << "# " << results["designs"].size() << " of " << protocol->entries().size()
                  << " designs done\n";
        return 0;
    }
    protocol->setThreads(o.threads);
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
    } catch (const std::runtime_error& e) {
        std::cerr << "dtf experiment: " << e.what() << "; the same command continues it\n";
        return 1;
    }
    line.reset();
    const nlohmann::json results = ExperimentProtocol::collect(o.out);
    std::cout << ExperimentProtocol::medianTable(results) << "\n"
              << ExperimentProtocol::costTable(results, o.out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "# " << results["designs"].size() << " of " << protocol->entries().size()
              << " designs done (" << base::formatDuration(seconds) << " this run); results in " << o.out
              << "/results.json and " << o.out << "/results.csv\n";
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
                    "hours on 2 cores) or smoke (a few minutes)")
        ->required();
    cmd->add_option("--missions", o->missions, "Missions to run, e.g. AB,CD,DE (default: all twelve)")
        ->delimiter(',');
    cmd->add_option("--designs", o->designs, "Designs per mission and method (default: the protocol's)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--methods", o->methods, "Methods (default mo,2so,manual; also 2so-seq, mo-rank)")
        ->delimiter(',');
    cmd->add_option("--missions-dir", o->missionsDir,
                    "Where the mission files and baseline/ are (default: the bundled missions)");
    cmd->add_option("--threads", o->threads,
                    "Simulations at a time (default: every core); under mpirun, per worker rank")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--out", o->out, "The experiment folder (created; rerun to continue)")->required();
    cmd->add_flag("--warm-start", o->warmStart,
                  "Every racing method's designs warm-started (dtf design --warm-start)");
    cmd->add_flag("--report", o->report,
                  "Print the median table of the designs finished so far and exit, running nothing");
    cmd->add_flag("--quiet", o->quiet, "No progress on standard error");
    return [o]() -> int { return experiment(*o); };
}

} // namespace dtf::app

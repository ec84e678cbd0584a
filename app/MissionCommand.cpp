// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/MissionCommand.h"

#include "app/ControllerChoice.h"
#include "core/design/RunFolder.h"
#include "core/evaluation/Evaluation.h"
#include "core/features/FeatureMap.h"
#include "core/mission/MissionFile.h"
#include "sim/SimulatorModel.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace dtf::app {

namespace {
struct MissionOptions {
    std::string file;
    bool json = false;
    std::string second; ///< compose: the second sub-mission's file
    std::string out;
};

int check(const MissionOptions& o) {
    try {
        const core::Mission m = core::MissionFile::load(o.file);
        std::cout << o.file << ": a valid mission" << (m.name.empty() ? "" : " " + m.name) << ", "
                  << m.duration << " s, " << m.subMissions.size() << " sub-mission"
                  << (m.subMissions.size() == 1 ? "" : "s") << ":\n";
        for (const core::SubMission& s : m.subMissions) {
            std::cout << "  " << s.label << " until " << s.end << " s, " << s.demonstrations.size()
                      << " demonstrations: " << s.description << "\n";
        }
        for (const std::string& w : core::MissionFile::warnings(m)) {
            std::cout << "  warning: " << w << "\n";
        }
        return 0;
    } catch (const core::MissionFileError& e) {
        std::cerr << "dtf mission check: " << e.what() << "\n";
        return 2;
    }
}

int features(const MissionOptions& o) {
    core::Mission m;
    try {
        m = core::MissionFile::load(o.file);
    } catch (const core::MissionFileError& e) {
        std::cerr << "dtf mission features: " << e.what() << "\n";
        return 2;
    }
    const std::vector<std::string> labels = core::FeatureMap::labels(m.floor, core::Mission::kRobots);
    if (o.json) {
        nlohmann::json j;
        j["labels"] = labels;
        for (const core::SubMission& s : m.subMissions) {
            nlohmann::json sub;
            sub["label"] = s.label;
            sub["target"] = core::demonstrationMean(m, s);
            for (const core::Demonstration& d : s.demonstrations) {
                sub["demonstrations"].push_back(core::demonstrationFeatures(m, d));
            }
            j["subMissions"].push_back(sub);
        }
        std::cout << j.dump(1) << "\n";
        return 0;
    }
    for (const core::SubMission& s : m.subMissions) {
        std::vector<std::vector<double>> demos;
        for (const core::Demonstration& d : s.demonstrations) {
            demos.push_back(core::demonstrationFeatures(m, d));
        }
        const std::vector<double> target = core::demonstrationMean(m, s);
        std::printf("sub-mission %s: mu* (mean of %zu demonstrations) and each demonstration's features\n",
                    s.label.c_str(), demos.size());
        std::printf("%-18s %8s", "feature", "mu*");
        for (std::size_t d = 0; d < demos.size(); ++d) {
            std::printf("   demo %zu", d);
        }
        std::printf("\n");
        for (std::size_t i = 0; i < target.size(); ++i) {
            std::printf("%-18s %8.5f", labels[i].c_str(), target[i]);
            for (const auto& phi : demos) {
                std::printf(" %8.5f", phi[i]);
            }
            std::printf("\n");
        }
    }
    return 0;
}

/// `dtf mission compose FIRST SECOND --out FILE`: a composite mission of two one-sub-mission files, as
/// the desktop program's *New mission from a pair* makes it.
int compose(const MissionOptions& o) {
    core::Mission first, second;
    try {
        first = core::MissionFile::load(o.file);
        second = core::MissionFile::load(o.second);
    } catch (const core::MissionFileError& e) {
        std::cerr << "dtf mission compose: " << e.what() << "\n";
        return 2;
    }
    if (std::filesystem::exists(o.out)) {
        std::cerr << "dtf mission compose: --out " << o.out << " exists: choose another file\n";
        return 2;
    }
    try {
        const core::Mission m = core::Mission::composite(first, second);
        core::MissionFile::save(m, o.out);
        std::cout << "wrote " << o.out << ": mission " << m.name << ", " << m.duration << " s\n";
        return 0;
    } catch (const std::invalid_argument& e) {
        std::cerr << "dtf mission compose: " << e.what() << "\n";
        return 2;
    } catch (const std::runtime_error& e) {
        std::cerr << "dtf mission compose: " << e.what() << "\n";
        return 2;
    }
}

struct EvaluateOptions {
    std::string mission;
    std::string run;
    ControllerChoice controller;
    core::EvaluationSettings settings;
    bool seedGiven = false;
    bool runsGiven = false;
    bool json = false;
};

int evaluate(EvaluateOptions o) {
    core::Mission m;
    core::ControllerDescription controller;
    std::string described = o.controller.describe();
    std::optional<core::DesignResult> recorded;
    int recordedModel = sim::kSimulatorModel;
    if (!o.run.empty()) {
        // A run folder: its controller on its own mission, by default on the seeds its score ran.
        try {
            const core::RunFolder folder(o.run);
            m = folder.mission();
            recorded = folder.result();
            recordedModel = folder.simulatorModel();
            o.mission = folder.missionFile();
        } catch (const core::RunFolderError& e) {
            std::cerr << "dtf evaluate: --run " << e.what() << "\n";
            return 2;
        } catch (const core::DesignSettingsError& e) {
            std::cerr << "dtf evaluate: --run " << e.what() << "\n";
            return 2;
        }
        controller = recorded->controller;
        described = "the controller of run " + o.run;
        if (!o.seedGiven) {
            o.settings.seed = recorded->score.seed;
        }
        if (!o.runsGiven) {
            o.settings.runs = recorded->score.runs;
        }
    } else {
        try {
            m = core::MissionFile::load(o.mission);
        } catch (const core::MissionFileError& e) {
            std::cerr << "dtf evaluate: --mission " << e.what() << "\n";
            return 2;
        }
        try {
            controller = o.controller.description(&m, o.mission);
        } catch (const std::invalid_argument& bad) {
            std::cerr << "dtf evaluate: " << bad.what() << "\n";
            return 2;
        }
    }
    core::Evaluation e;
    try {
        // As every runner runs the mission: after its lead-in, when it has one.
        e = core::evaluate(m, controller, o.settings);
    } catch (const std::invalid_argument& bad) {
        std::cerr << "dtf evaluate: " << bad.what() << "\n";
        return 2;
    }
    // The design's own score runs: the result must be the recorded one, if this is the simulator it ran on.
    const bool sameRuns = recorded && e.seeds == recorded->score.seeds;
    const bool sameModel = recordedModel == sim::kSimulatorModel;
    if (o.json) {
        nlohmann::json j;
        j["mission"] = o.mission;
        j["controller"] = described;
        j["runs"] = o.settings.runs;
        j["seed"] = o.settings.seed;
        j["seeds"] = e.seeds;
        j["L2"] = e.l2;
        j["simulatorModel"] = sim::kSimulatorModel;
        if (recorded) {
            j["run"] = o.run;
            j["recorded"] = {{"L2", recorded->score.l2},
                             {"seeds", recorded->score.seeds},
                             {"simulatorModel", recordedModel}};
        }
        for (std::size_t s = 0; s < e.subMissions.size(); ++s) {
            nlohmann::json sub;
            sub["label"] = e.subMissions[s].label;
            sub["d"] = e.subMissions[s].distance;
            sub["mu"] = e.subMissions[s].mean;
            sub["muTarget"] = e.subMissions[s].target;
            nlohmann::json perRun = nlohmann::json::array();
            for (const auto& run : e.runs) {
                perRun.push_back(
                    {{"features", run[s]}, {"d", core::featureDistance(run[s], e.subMissions[s].target)}});
            }
            sub["runs"] = perRun;
            j["subMissions"].push_back(sub);
        }
        std::cout << j.dump(1) << "\n";
        return 0;
    }
    std::cout << "mission " << (m.name.empty() ? o.mission : m.name) << ", " << described << ", "
              << o.settings.runs << " runs from seed " << o.settings.seed
              << (sameRuns ? " (the seeds of the design's score)" : "") << " on " << e.threads << " thread"
              << (e.threads == 1 ? "" : "s") << "\n";
    std::cout << "seeds:";
    for (const std::uint64_t seed : e.seeds) {
        std::cout << " " << seed;
    }
    std::cout << "\n";
    for (std::size_t s = 0; s < e.subMissions.size(); ++s) {
        std::printf("d%zu (%s) = %.6f\n", s + 1, e.subMissions[s].label.c_str(), e.subMissions[s].distance);
    }
    std::printf("L2     = %.6f\n", e.l2);
    if (recorded && !sameModel) {
        // Another simulator gives another number on the same seeds: say so rather than "DIFFERENT".
        std::printf("recorded L2 %.6f on %s, but on simulator model %d; this program simulates model %d, so "
                    "the numbers are of two simulators\n",
                    recorded->score.l2, sameRuns ? "the same seeds" : "its own seeds", recordedModel,
                    sim::kSimulatorModel);
    } else if (recorded) {
        std::printf(
            "recorded L2 %.6f on %s\n", recorded->score.l2,
            sameRuns ? (e.l2 == recorded->score.l2 ? "the same seeds: the same" : "the same seeds: DIFFERENT")
                     : "its own seeds");
    }
    return 0;
}
} // namespace

std::function<int()> addMissionCommand(CLI::App& dtf) {
    auto o = std::make_shared<MissionOptions>();
    CLI::App* mission = dtf.add_subcommand("mission", "Check mission files and show their features");
    mission->require_subcommand(1);
    CLI::App* chk = mission->add_subcommand("check", "Validate a mission file and say what is wrong");
    chk->add_option("file", o->file, "Mission file (JSON)")->required();
    CLI::App* feat =
        mission->add_subcommand("features", "Print each sub-mission's mu* and the feature vector "
                                            "of each demonstration");
    feat->add_option("file", o->file, "Mission file (JSON)")->required();
    feat->add_flag("--json", o->json, "Print as JSON");
    CLI::App* comp = mission->add_subcommand(
        "compose", "A composite mission of two one-sub-mission files, one after the other (A then D: AD)");
    comp->add_option("first", o->file, "The first sub-mission's file, e.g. missions/A.json")->required();
    comp->add_option("second", o->second, "The second sub-mission's file")->required();
    comp->add_option("--out", o->out, "The composite mission's file (must not exist)")->required();
    return [o, chk, feat, comp]() -> int {
        return chk->parsed() ? check(*o) : feat->parsed() ? features(*o) : comp->parsed() ? compose(*o) : 2;
    };
}

std::function<int()> addEvaluateCommand(CLI::App& dtf) {
    auto o = std::make_shared<EvaluateOptions>();
    CLI::App* cmd =
        dtf.add_subcommand("evaluate", "Score a controller on a mission: d per sub-mission and L2 "
                                       "(distance of the mean features of N runs to the demonstrations)");
    auto* mission = cmd->add_option("--mission", o->mission, "Mission file, e.g. missions/AB.json");
    auto* run = cmd->add_option("--run", o->run,
                                "A design's run folder: its controller on its own mission, by default on the "
                                "seeds of its score (which gives the recorded L2)");
    auto* fsm = cmd->add_option("--fsm", o->controller.fsm, "An AutoMoDe FSM string (quoted, one argument)");
    auto* file = cmd->add_option("--controller", o->controller.controllerFile, "A dtf-controller file");
    auto* base = cmd->add_flag("--baseline", o->controller.baseline,
                               "The manual baseline (missions/baseline/ next to the mission file)");
    fsm->excludes(file)->excludes(base)->excludes(run);
    file->excludes(base)->excludes(run);
    base->excludes(run);
    mission->excludes(run);
    cmd->add_option("--runs", o->settings.runs, "Simulations (with --run: as many as its score)")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str()
        ->each([o](const std::string&) { o->runsGiven = true; });
    cmd->add_option("--seed", o->settings.seed,
                    "Seed of the first run (each run gets its own; with --run: its score's)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str()
        ->each([o](const std::string&) { o->seedGiven = true; });
    cmd->add_option("--threads", o->settings.threads, "Threads (0: every core); results do not depend on it")
        ->check(CLI::Range(0, 1024))
        ->capture_default_str();
    cmd->add_flag("--json", o->json, "Print as JSON, with mu per sub-mission and the per-run values");
    return [o]() -> int {
        if (o->run.empty() && o->mission.empty()) {
            std::cerr << "dtf evaluate: give --mission FILE with a controller, or --run DIR\n";
            return 2;
        }
        if (o->run.empty() && !o->controller.given()) {
            std::cerr << "dtf evaluate: give the controller: --fsm, --controller or --baseline\n";
            return 2;
        }
        return evaluate(*o);
    };
}

} // namespace dtf::app

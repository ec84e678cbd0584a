// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/ExperimentProtocol.h"

#include "base/AtomicFile.h"
#include "base/FolderLock.h"
#include "base/JsonFile.h"
#include "core/design/ManualBaseline.h"
#include "core/design/RunFolder.h"
#include "core/experiment/DesignScheduler.h"
#include "core/mission/MissionFile.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>

namespace dtf::core {

namespace fs = std::filesystem;

const std::vector<std::string>& ProtocolPreset::paperMissions() {
    static const std::vector<std::string> all{"AB", "BA", "CB", "BC", "CD", "DC",
                                              "EA", "AE", "BE", "EB", "DE", "ED"};
    return all;
}

std::optional<ProtocolPreset> ProtocolPreset::named(const std::string& name) {
    const std::optional<DesignBudget> budget = DesignBudget::named(name);
    if (!budget) {
        return std::nullopt;
    }
    ProtocolPreset p;
    p.name = name;
    p.missions = paperMissions();
    p.budget = *budget;
    // paper: 10 designs; quick: 3, about 3.3 hours of DTF-MO and DTF-2SO for the 12 missions on 2 cores;
    // smoke: one per mission and method, a few minutes for all 12.
    p.designs = name == "paper" ? 10 : name == "quick" ? 3 : 1;
    return p;
}

nlohmann::json ProtocolPreset::json() const {
    nlohmann::json methodKeys = nlohmann::json::array();
    for (DesignMethod m : methods) {
        methodKeys.push_back(std::string(methodKey(m)));
    }
    nlohmann::json j = {{"protocol", name}, {"methods", methodKeys}};
    budget.writeTo(j);
    if (warmStart) { // only when on: an experiment folder of before reads as the same settings
        j["warmStart"] = true;
    }
    return j;
}

nlohmann::json ExperimentProtocol::readProtocol(const std::string& out) {
    const fs::path marker = fs::path(out) / "protocol.json";
    if (!fs::exists(marker)) {
        return nullptr;
    }
    try {
        const nlohmann::json j = base::loadJson(marker.string());
        base::checkFormatVersion(base::JsonField(j, marker.string()), "dtf-experiment", 1);
        return j;
    } catch (const base::JsonFileError& e) {
        throw std::invalid_argument(e.what());
    }
}

nlohmann::json ExperimentProtocol::protocolJson() const {
    nlohmann::json mine = preset_.json();
    mine["format"] = "dtf-experiment";
    mine["version"] = 1;
    return mine;
}

ExperimentProtocol::ExperimentProtocol(ProtocolPreset preset, std::string missionsFolder, std::string out)
    : preset_(std::move(preset)), missions_(std::move(missionsFolder)), out_(std::move(out)) {
    const nlohmann::json theirs = readProtocol(out_);
    if (!theirs.is_null() && theirs != protocolJson()) {
        throw std::invalid_argument(out_ + " holds an experiment of other settings (" +
                                    (fs::path(out_) / "protocol.json").string() + ": protocol " +
                                    theirs.value("protocol", "?") + "): choose another --out");
    }
    if (theirs.is_null() && fs::exists(out_) && !(fs::is_directory(out_) && fs::is_empty(out_))) {
        throw std::invalid_argument(out_ + " exists and holds no experiment: choose another --out");
    }
    for (const std::string& m : preset_.missions) {
        const fs::path file = fs::path(missions_) / (m + ".json");
        if (!fs::exists(file)) {
            throw std::invalid_argument("--missions: no mission " + m + " (" + file.string() +
                                        " is missing)");
        }
    }
    for (int n = 1; n <= preset_.designs; ++n) {
        for (const std::string& m : preset_.missions) {
            for (DesignMethod method : preset_.methods) {
                entries_.push_back({m, method, n,
                                    (fs::path(out_) / "runs" / m / std::string(methodKey(method)) /
                                     ("design-" + std::to_string(n)))
                                        .string()});
            }
        }
    }
    // Every mission and method checked now, so that a setting that cannot work stops the experiment before
    // anything is written, not hours in when its turn comes.
    for (const std::string& m : preset_.missions) {
        const Mission& mission =
            loaded_.emplace(m, MissionFile::load((fs::path(missions_) / (m + ".json")).string()))
                .first->second;
        for (DesignMethod method : preset_.methods) {
            try {
                const DesignSettings s = settingsFor({m, method, 1, {}});
                s.check(mission);
                if (method == DesignMethod::Manual) {
                    baselineFolderFor(mission, s.missionPath);
                }
            } catch (const ControllerFileError& e) {
                throw std::invalid_argument("protocol " + preset_.name + ", manual on " + m + ": " +
                                            e.what());
            } catch (const DesignSettingsError& e) {
                throw std::invalid_argument("protocol " + preset_.name + ", " +
                                            std::string(methodKey(method)) + " on " + m + ": " + e.what());
            }
        }
    }
}

DesignSettings ExperimentProtocol::settingsFor(const ExperimentEntry& e) const {
    DesignSettings s;
    s.missionPath = (fs::path(missions_) / (e.mission + ".json")).string();
    s.method = e.method;
    s.budget = preset_.budget;
    s.seed = static_cast<std::uint64_t>(e.design);
    s.warmStart = preset_.warmStart && e.method != DesignMethod::Manual;
    return s;
}

bool ExperimentProtocol::run() {
    std::error_code ec;
    fs::create_directories(out_, ec);
    if (ec) {
        throw std::invalid_argument(out_ + ": cannot create the folder (" + ec.message() + ")");
    }
    // One process at a time works through an experiment folder (each design also locks its own).
    std::optional<base::FolderLock> lock;
    try {
        lock.emplace(out_);
    } catch (const base::FolderLockError& e) {
        throw RunFolderError(e.what());
    }
    if (readProtocol(out_).is_null()) {
        base::AtomicFile::writeAll((fs::path(out_) / "protocol.json").string(),
                                   protocolJson().dump(2) + "\n");
    }
    std::vector<const ExperimentEntry*> todo;
    for (const ExperimentEntry& e : entries_) {
        if (!RunFolder(e.folder).finished()) {
            todo.push_back(&e);
        }
    }
    std::unique_ptr<LocalSimulationPool> local;
    if (pool_ == nullptr) {
        local = std::make_unique<LocalSimulationPool>(threads_);
    }
    SimulationPool& pool = pool_ != nullptr ? *pool_ : *local;
    const SlotUsage before = pool.usage();
    DesignScheduler scheduler(pool, maxDesigns_);
    // The callbacks hear one design at a time; the progress heard is the first open design's.
    std::mutex callbacks;
    std::set<std::size_t> open;
    std::vector<DesignScheduler::Task> tasks;
    for (std::size_t n = 0; n < todo.size(); ++n) {
        tasks.push_back([&, n](SimulationPool& view, std::stop_token stop) {
            const ExperimentEntry& e = *todo[n];
            const int index = static_cast<int>(&e - entries_.data()) + 1;
            {
                const std::lock_guard one(callbacks);
                open.insert(n);
                if (start_) {
                    start_(e, index, static_cast<int>(entries_.size()));
                }
            }
            std::optional<DemonstrationDesign> d;
            if (RunFolder(e.folder).holdsRun()) {
                d.emplace(DemonstrationDesign::open(e.folder));
            } else {
                d.emplace(DemonstrationDesign::create(e.folder, settingsFor(e), loaded_.at(e.mission)));
            }
            d->setThreads(threads_);
            d->setPool(&view);
            d->setStopToken(stop);
            if (progress_) {
                d->onProgress([&, n](const DesignProgress& p) {
                    const std::lock_guard one(callbacks);
                    if (!open.empty() && *open.begin() == n) {
                        progress_(p);
                    }
                });
            }
            const bool done = d->run().has_value();
            const std::lock_guard one(callbacks);
            open.erase(n);
            return done;
        });
    }
    const bool complete = scheduler.run(tasks, stop_, [&](std::size_t) { writeResults(out_, missions_); });
    usage_ = pool.usage().since(before);
    writeResults(out_, missions_);
    return complete;
}

ResultsTable ExperimentProtocol::results(const std::string& out, const std::string& bundledMissions) {
    const fs::path runs = fs::path(out) / "runs";
    if (!fs::is_directory(runs)) {
        return {};
    }
    return ResultsTable::fromRuns(runs.string(), out, bundledMissions);
}

void ExperimentProtocol::writeResults(const std::string& out, const std::string& bundledMissions) {
    const ResultsTable t = results(out, bundledMissions);
    nlohmann::json j = t.json();
    j["protocol"] = readProtocol(out);
    base::AtomicFile::writeAll((fs::path(out) / "results.json").string(), j.dump(1) + "\n");
    base::AtomicFile::writeAll((fs::path(out) / "results.csv").string(), t.csv());
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DemonstrationDesign.h"
#include "core/experiment/ResultsTable.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace dtf::core {

/// The budgets of a protocol: how many designs of each method per mission, and each design's budget.
struct ProtocolPreset {
    std::string name;
    std::vector<std::string> missions; ///< by default
    int designs = 10;
    DesignBudget budget;
    std::vector<DesignMethod> methods{DesignMethod::Mo, DesignMethod::TwoSo, DesignMethod::Manual};
    bool warmStart = false; ///< every racing method's designs warm-started (DesignSettings::warmStart)

    /// paper: the paper's protocol (12 missions x 10 designs of DesignBudget::paper()); quick: 3 designs of
    /// DesignBudget::quick(), the same shape in a few hours on a 2-core machine; smoke: 1 design of
    /// DesignBudget::smoke(), a few minutes, to see that all works.
    static std::optional<ProtocolPreset> named(const std::string& name);
    static const std::vector<std::string>& paperMissions();
    nlohmann::json json() const;
};

/// One design of an experiment, as the results file lists it.
struct ExperimentEntry {
    std::string mission;
    DesignMethod method = DesignMethod::Mo;
    int design = 0; ///< 1 ...
    std::string folder;
};

/// The experimental protocol of the paper on the command line: every mission x method x design in its
/// own run folder under `out`/runs/, skipped when finished and resumed when begun, so rerunning the same
/// command after a kill continues where it stopped (every design that was open); after each design the
/// results are written again to `out`/results.json and `out`/results.csv (ResultsTable). The designs run
/// side by side over one pool, each exactly as it would alone. The tables are ExperimentReport's.
class ExperimentProtocol {
public:
    /// Checks everything and writes nothing: throws std::invalid_argument when `out` holds an experiment
    /// of other settings, or a mission is not in missionsFolder, or a method cannot design for one.
    ExperimentProtocol(ProtocolPreset preset, std::string missionsFolder, std::string out);

    const std::vector<ExperimentEntry>& entries() const { return entries_; }
    const std::string& missionsFolder() const { return missions_; }
    void setThreads(int t) { threads_ = t; }
    /// Where the designs' simulations run (default: threads here). Not owned.
    void setPool(SimulationPool* pool) { pool_ = pool; }
    /// How many designs run side by side over the pool at most (DesignScheduler; 0: enough to keep
    /// every slot busy, DesignScheduler::defaultOpen).
    void setMaxDesigns(int n) { maxDesigns_ = n; }
    /// Called as each design begins (from its own thread, one call at a time).
    void onDesignStart(std::function<void(const ExperimentEntry&, int index, int count)> f) {
        start_ = std::move(f);
    }
    /// The progress of the first design still open (one call at a time).
    void onProgress(std::function<void(const DesignProgress&)> f) { progress_ = std::move(f); }
    void setStopToken(std::stop_token t) { stop_ = std::move(t); }

    /// Creates the experiment folder (its protocol.json) when new, and runs what is not done yet, several
    /// designs at once (DesignScheduler); false when stopped by the stop token.
    bool run();
    /// How busy the pool's slots were during the last run().
    const SlotUsage& usage() const { return usage_; }

    /// The finished designs of the experiment in `out` (none when there is none yet).
    static ResultsTable results(const std::string& out, const std::string& bundledMissions = {});
    /// Writes results.json and results.csv of the experiment in `out`, atomically.
    static void writeResults(const std::string& out, const std::string& bundledMissions = {});
    /// The protocol.json of the experiment in `out`, checked (its format and version); null when `out`
    /// holds none. Throws std::invalid_argument naming the file and field when it is broken.
    static nlohmann::json readProtocol(const std::string& out);

private:
    DesignSettings settingsFor(const ExperimentEntry& e) const;
    nlohmann::json protocolJson() const;

    ProtocolPreset preset_;
    std::string missions_;
    std::string out_;
    std::vector<ExperimentEntry> entries_;
    std::map<std::string, Mission> loaded_; ///< the missions, read (and checked) by the constructor
    int threads_ = 0;
    int maxDesigns_ = 0;
    SimulationPool* pool_ = nullptr;
    SlotUsage usage_;
    std::function<void(const ExperimentEntry&, int, int)> start_;
    std::function<void(const DesignProgress&)> progress_;
    std::stop_token stop_;
};

} // namespace dtf::core

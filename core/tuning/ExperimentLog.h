// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/Scenario.h"
#include "core/tuning/TuningSpace.h"

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace dtf::core {

/// One target run: configuration (id from 1), entry (index into the instance/seed list), the instance
/// and seed it stands for, and the cost returned.
struct Experiment {
    int configuration = 0;
    int entry = 0;
    int instance = 0;
    std::uint64_t seed = 0;
    double cost = 0.0;
    bool operator==(const Experiment&) const = default;
};

/// A tuning run's state on disk: the experiment log (JSON lines, one experiment each, the switches of a
/// configuration with its first experiment) and the checkpoint beside it (`path + ".checkpoint"`). The log
/// is the state: a resumed run replays what it holds. After every race step the new experiments are
/// appended and flushed (a killed process loses nothing), synced to disk at most once a second; the
/// checkpoint is overwritten in place by one write of a fixed-size record, which a kill cannot cut, and
/// at the end replaced, durably, with the final elites.
class ExperimentLog {
public:
    ExperimentLog(std::string path, const TuningSpace& space, const Scenario& scenario);
    ~ExperimentLog();
    ExperimentLog(const ExperimentLog&) = delete;
    ExperimentLog& operator=(const ExperimentLog&) = delete;

    /// The experiments a log file holds, up to a line a kill may have cut short.
    static std::vector<Experiment> read(const std::string& path);
    /// The command line each configuration of a log file has (from its first experiment), by id.
    static std::map<int, std::string> readSwitches(const std::string& path);

    /// Opens an existing log to continue it: its complete records are kept (a cut last line dropped) and
    /// returned, and only later experiments are written.
    std::vector<Experiment> resume();
    /// After resume(): the command line the log gives for each configuration id (from its first
    /// experiment), to check that the resumed run draws the same configurations.
    const std::map<int, std::string>& loggedSwitches() const { return loggedSwitches_; }
    /// Writes what `experiments` holds beyond what is logged, and the checkpoint of race step `step` of
    /// `iteration`; step 0 is the end of the run, with `elites`.
    void commit(int iteration, int step, const std::vector<Experiment>& experiments,
                const std::vector<Configuration>& configurations, const std::vector<int>& elites);

private:
    std::string path_;
    const TuningSpace& space_;
    Scenario scenario_;
    std::size_t logged_ = 0;
    int switchesLogged_ = 0; ///< configurations whose switches the log holds
    std::map<int, std::string> loggedSwitches_;
    double lastSync_ = 0.0;
    std::FILE* log_ = nullptr; ///< the experiment log, open while running
    int checkpoint_ = -1;      ///< the checkpoint, open while running
};

} // namespace dtf::core

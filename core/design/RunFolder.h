// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/FolderLock.h"
#include "core/design/DesignCost.h"
#include "core/design/DesignResult.h"
#include "core/design/DesignSettings.h"
#include "core/design/DesignTiming.h"
#include "core/design/IterationRecord.h"
#include "core/design/RunFolderError.h"
#include "core/learning/ApprenticeshipLearning.h"
#include "core/mission/Mission.h"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dtf::core {

/// Where a run folder stands.
enum class RunState {
    Empty,    ///< no run (no settings)
    Running,  ///< this process works on it
    InUse,    ///< another process works on it (dtf design, another window, another machine's mount)
    Failed,   ///< its last attempt ended in an error (failure()), which a resume may not cure
    Stopped,  ///< stopped or killed part-way: a resume continues it
    Finished, ///< it has its result
};

/// "empty", "running", "busy", "failed", "stopped", "finished".
std::string_view stateKey(RunState s);

/// The one model of a design's run folder: every file in it is read and written here and nowhere else
/// (docs/run-folder.md has the files and their formats). A folder is self-contained: it holds the mission
/// it ran, so it can be read, replayed and scored anywhere, without the bundled missions.
///
/// The object only names the folder; every reader reads its file when called (a run being written by
/// another process is seen as it is now) and throws RunFolderError naming the file, the field and the
/// problem. Versioned formats are checked: an older version is read, a newer one refused.
class RunFolder {
public:
    explicit RunFolder(std::string path);
    const std::string& path() const { return path_; }

    /// Begins a new run in `path`, which must not exist or be empty (nothing is overwritten): writes the
    /// mission as it is run, then the settings with the program's version and commit and the simulator model.
    /// From then on the folder holds a run that can be resumed. A mission file named by the settings must
    /// hold `mission` itself: a run never names a file whose content differs from what it ran.
    static RunFolder create(const std::string& path, const DesignSettings& settings, const Mission& mission);

    /// Whether `path` holds a run (its settings).
    static bool holdsRun(const std::string& path);
    /// Every folder under `root` (itself included) that holds a run, sorted by path.
    static std::vector<RunFolder> under(const std::string& root);

    bool holdsRun() const { return holdsRun(path_); }
    bool finished() const;
    RunState state() const;
    /// Who holds the folder ("process 12 on host h since ..."), or empty.
    std::string holder() const;
    /// Why the last attempt failed, or empty when it did not (or the run has finished since).
    std::string failure() const;

    DesignSettings settings() const;
    /// The version and commit of the program that began the run ("0.1.0, commit 1a2b..."), or empty.
    std::string program() const;
    /// The simulator model the run was begun on (sim/SimulatorModel.h); 1 for folders written before
    /// folders recorded it.
    int simulatorModel() const;
    /// Throws RunFolderError, saying which model and program began it, unless the run was begun on this
    /// program's simulator model: a design goes on only on the model it began on.
    void checkSimulatorModel() const;
    /// The mission as it was run.
    Mission mission() const;
    /// Whether the folder holds its mission (archives of an earlier version left it out).
    bool holdsMission() const;
    /// The files a person or another tool opens: the mission as run, and the designed controller (a
    /// `dtf-controller` file, for `dtf simulate --controller` and the AutoMoDe tooling).
    std::string missionFile() const;
    std::string controllerFile() const;
    /// Throws RunFolderError when the run has not finished.
    DesignResult result() const;
    /// The learning record so far.
    std::vector<IterationRecord> iterations() const;
    /// What the finished design spent, when it recorded it.
    std::optional<DesignCost> cost() const;
    std::optional<DesignTiming> timing() const;

    // Writing: by the process that holds the lock.

    /// Takes the folder for this process; throws RunFolderError naming the holder when it is in use.
    std::unique_ptr<base::FolderLock> lock() const;
    /// The experiment log of a race (its checkpoint lies beside it).
    std::string raceLog(int loop, int iteration) const;
    /// One line of the learning record: the iteration's w, t, mu, d, L2 and machine.
    static std::string iterationLine(int loop, const LearningIteration& it);
    /// Replaces the learning record with these lines, atomically.
    void writeIterations(const std::vector<std::string>& lines) const;
    /// Rewrites the timing; `durable` syncs it to disk (the last write of a sitting).
    void writeTiming(const DesignTiming& t, bool durable) const;
    /// The end of a design: its controller, cost and result, the result last (its presence marks a
    /// finished run).
    void writeFinish(const DesignResult& result, const DesignCost& cost) const;
    void writeFailure(const std::string& reason) const;
    void clearFailure() const;

    /// A change of the folder that the paths a run names begin with (its mission file, the manual
    /// baseline's folder): this machine's absolute path to the missions, say, back to the path as given.
    struct PathChange {
        std::string from;
        std::string to;
    };

    /// Copies a finished run into `destination` (created, empty) without its race logs, which are most
    /// of its size: what an archive keeps. The result is written in the current format. A folder written
    /// by a version that left the mission out of archives (when it was the bundled file, byte for byte)
    /// takes a copy of `missionFile` instead; `paths`, when given, changes the paths the run names.
    void copyFinishedTo(const std::string& destination, const std::string& missionFile = {},
                        const std::optional<PathChange>& paths = std::nullopt) const;

private:
    std::string file(std::string_view name) const;
    std::string path_;
};

} // namespace dtf::core

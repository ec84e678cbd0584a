// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/ExperimentArchive.h"

#include "base/AtomicFile.h"
#include "base/FolderLock.h"
#include "core/design/RunFolder.h"
#include "core/experiment/ExperimentProtocol.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

namespace dtf::core {

namespace fs = std::filesystem;

namespace {
/// Copies `from`'s protocol.json into `to`, refusing when `to` holds an experiment of other settings.
void carryProtocol(const std::string& from, const std::string& to) {
    const nlohmann::json mine = ExperimentProtocol::readProtocol(from);
    if (mine.is_null()) {
        throw std::invalid_argument(from + ": holds no experiment (no protocol.json)");
    }
    const nlohmann::json theirs = ExperimentProtocol::readProtocol(to);
    if (!theirs.is_null() && theirs != mine) {
        throw std::invalid_argument(to + " holds an experiment of other settings than " + from);
    }
    std::error_code ec;
    fs::create_directories(to, ec);
    if (ec) {
        throw std::invalid_argument(to + ": cannot create the folder (" + ec.message() + ")");
    }
    if (theirs.is_null()) {
        base::AtomicFile::writeAll((fs::path(to) / "protocol.json").string(), mine.dump(2) + "\n");
    }
}

/// Copies every finished design under `from`/runs that `to` does not hold finished.
int copyFinished(const std::string& from, const std::string& to, const std::string& missionsFolder,
                 const std::optional<RunFolder::PathChange>& paths) {
    const fs::path runs = fs::path(from) / "runs";
    if (!fs::is_directory(runs)) {
        return 0;
    }
    int copied = 0;
    for (const RunFolder& f : RunFolder::under(runs.string())) {
        if (!f.finished()) {
            continue;
        }
        const fs::path dest = fs::path(to) / fs::relative(f.path(), from);
        if (RunFolder(dest.string()).finished()) {
            continue;
        }
        std::string missionFile;
        if (!f.holdsMission()) {
            const std::string name = f.result().mission;
            const fs::path file = fs::path(missionsFolder) / (name + ".json");
            if (missionsFolder.empty() || !fs::exists(file)) {
                throw std::invalid_argument(f.path() +
                                            " holds no mission.json (archived by an earlier "
                                            "version): give the folder of its mission " +
                                            name + " (--missions-dir)");
            }
            missionFile = file.string();
        }
        std::error_code ec;
        fs::remove_all(dest, ec); // begun there and not finished: the finished one replaces it
        f.copyFinishedTo(dest.string(), missionFile, paths);
        ++copied;
    }
    return copied;
}
} // namespace

int ExperimentArchive::save(const std::string& out, const std::string& archive,
                            const std::string& missionsFolder) {
    carryProtocol(out, archive);
    std::optional<RunFolder::PathChange> paths;
    if (!missionsFolder.empty() && fs::is_directory(missionsFolder)) {
        // "/home/me/dtf/missions/..." back to "missions/..." (the folder as given, with its separator).
        const std::string given = fs::path(missionsFolder).lexically_normal().string();
        const std::string absolute = fs::canonical(missionsFolder).string();
        if (given != absolute) {
            paths = RunFolder::PathChange{absolute + "/", (given.ends_with('/') ? given : given + "/")};
        }
    }
    return copyFinished(out, archive, {}, paths);
}

int ExperimentArchive::restore(const std::string& archive, const std::string& out,
                               const std::string& missionsFolder) {
    carryProtocol(archive, out);
    // Not while the experiment runs: it may be writing a design this would replace.
    std::optional<base::FolderLock> lock;
    try {
        lock.emplace(out);
    } catch (const base::FolderLockError& e) {
        throw std::invalid_argument(e.what());
    }
    return copyFinished(archive, out, missionsFolder, std::nullopt);
}

} // namespace dtf::core

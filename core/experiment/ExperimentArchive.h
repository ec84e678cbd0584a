// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

namespace dtf::core {

/// An experiment's finished designs kept small enough to commit, and put back: an experiment longer than a
/// machine lasts goes on where it stopped on the next one. A kept design is its run folder without the race
/// logs, which are most of its size (about 1.5 MB a loop); it still holds its mission, settings, learning
/// record, controller, result, cost and timing, so it opens, replays and scores anywhere as it is.
///
/// Designs not finished stay behind: a restored experiment runs them again.
struct ExperimentArchive {
    /// Keeps the finished designs of the experiment in `out` in `archive` (created when missing), with its
    /// protocol.json; designs the archive holds already are left as they are. Returns how many were added.
    /// The paths into `missionsFolder` that a design names (its mission file, the manual baseline's
    /// folder) are kept as `missionsFolder` is given, so that no machine's own folders land in the
    /// archive. Throws std::invalid_argument when `out` holds no experiment, or `archive` one of other
    /// settings.
    static int save(const std::string& out, const std::string& archive,
                    const std::string& missionsFolder = {});

    /// Puts the designs of `archive` into the experiment folder `out` (created when missing), which must be
    /// of the same settings; a design begun in `out` and not finished is replaced by the archive's, a
    /// finished one left alone. A design archived by a version that left the mission out takes it from
    /// `missionsFolder` (the mission file of its name there). Returns how many were restored.
    static int restore(const std::string& archive, const std::string& out,
                       const std::string& missionsFolder = {});
};

} // namespace dtf::core

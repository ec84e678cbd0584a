// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <ostream>
#include <string>
#include <utility>

namespace dtf::core {

/// A whole `dtf tune` run, as irace runs a scenario file: reads the scenario (refusing the options dtf does
/// not do, or with ignoreUnsupported warning about them) and the files it names, drops forbidden initial
/// configurations, races with the scenario's external target runner (continuing the log's run when asked
/// to), runs the testing phase, and reports as irace does (TuningReport).
class TuningRun {
public:
    /// What the command line adds to the scenario.
    struct Options {
        std::string scenario; ///< the scenario file
        std::string log;      ///< the experiment log; empty: dtf-tune.log in the scenario's execDir
        bool resume = false; ///< continue the run of an existing log (without it, an existing log is refused)
        int parallel = 0;    ///< target runs at a time; 0: the scenario's
        long long seed = -1; ///< below 0: the scenario's
        bool json = false;   ///< report as JSON
        bool quiet = false;  ///< no progress lines (the scenario's quiet silences everything)
        bool ignoreUnsupported = false; ///< run without the options dtf does not do, each named in a warning
    };

    /// dtf's exit statuses.
    static constexpr int kDone = 0;     ///< the run is complete and reported
    static constexpr int kFailed = 1;   ///< a target runner failed; the log keeps the run for --resume
    static constexpr int kBadInput = 2; ///< a file or option cannot be used; said in one line each

    explicit TuningRun(Options options) : options_(std::move(options)) {}

    /// Runs it: the report on `out`; progress, irace's notes, warnings and errors on `err`, each line
    /// starting "dtf tune: " but for irace's own lines ("# ..."). Returns the exit status. Other failures
    /// (the log cannot be written, say) are thrown.
    int run(std::ostream& out, std::ostream& err) const;

private:
    Options options_;
};

} // namespace dtf::core

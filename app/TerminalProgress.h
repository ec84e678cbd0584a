// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/Cluster.h"
#include "base/Duration.h"
#include "core/design/DemonstrationDesign.h"

#include <atomic>
#include <stop_token>
#include <string>
#include <thread>

namespace dtf::app {

using base::formatDuration;

/// The progress line of a design on standard error: rewritten in place on a terminal, else a new line
/// every `interval` seconds and whenever the iteration changes (for logs of batch jobs).
class TerminalProgress {
public:
    explicit TerminalProgress(std::string prefix, double interval = 30.0);
    ~TerminalProgress();
    void show(const core::DesignProgress& p);
    /// Ends the line in place, if one is shown.
    void done();

private:
    std::string prefix_;
    double interval_;
    bool terminal_ = false;
    bool shown_ = false;
    double last_ = -1e9;
    int lastIteration_ = -1;
};

/// Turns SIGINT and SIGTERM into a stop request while alive, so a run stops between race steps with its
/// checkpoint written (a second signal kills at once, as usual). Given the cluster, its pool also gives up
/// waiting for worker ranks on a signal (mpirun signals rank 0 when another rank dies).
class StopOnSignal {
public:
    explicit StopOnSignal(Cluster* cluster = nullptr);
    ~StopOnSignal();
    std::stop_token token() const { return source_.get_token(); }
    bool stopped() const { return source_.stop_requested(); }

private:
    std::stop_source source_;
    Cluster* cluster_;
    std::jthread watcher_;
};

} // namespace dtf::app

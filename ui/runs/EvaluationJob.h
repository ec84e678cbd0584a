// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/runs/BackgroundJob.h"
#include "ui/runs/SeedScores.h"

#include <QString>

#include <optional>

namespace dtf::ui {

/// A finished run's controller scored on more seeds, off the GUI thread: core::evaluate on its own
/// mission, as `dtf evaluate --run FOLDER --runs N --seed S` scores it (the same function, so the same
/// numbers), its simulations handed to the pool a few at a time so that progress comes back and a cancel
/// takes effect within a few simulations.
class EvaluationJob : public BackgroundJob {
    Q_OBJECT
public:
    EvaluationJob(QString folder, int runs, std::uint64_t seed, int threads, QObject* parent = nullptr);
    ~EvaluationJob() override; ///< cancels and waits

    QString folder() const { return folder_; }
    int runs() const { return runs_; }
    std::uint64_t seed() const { return seed_; }
    /// Once finished with completed = true.
    const std::optional<SeedScores>& result() const { return result_; }

signals:
    void progressed(int done, int total);

private:
    void work(std::stop_token stop) override;

    QString folder_;
    int runs_;
    std::uint64_t seed_;
    int threads_;
    std::optional<SeedScores> result_;
};

} // namespace dtf::ui

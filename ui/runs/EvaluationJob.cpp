// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/EvaluationJob.h"

#include "core/design/RunFolder.h"
#include "core/evaluation/SimulationPool.h"

#include <functional>

namespace dtf::ui {

namespace {
struct Cancelled {};

/// A pool that runs a batch a few jobs at a time through another, saying after each how many are done and
/// stopping between them. Results stay in job order, so the evaluation is the one the whole batch gives.
class SteppedPool final : public core::SimulationPool {
public:
    SteppedPool(core::SimulationPool& inner, std::stop_token stop, std::function<void(int, int)> done)
        : inner_(inner), stop_(std::move(stop)), done_(std::move(done)) {}

    int addMission(const core::Mission& mission) override { return inner_.addMission(mission); }
    std::vector<core::RunFeatures> run(const std::vector<core::SimulationJob>& jobs,
                                       std::stop_token) override {
        std::vector<core::RunFeatures> out;
        out.reserve(jobs.size());
        // Two jobs per slot: the slots stay busy, and a cancel waits for two simulations at most.
        const std::size_t step = static_cast<std::size_t>(std::max(1, 2 * inner_.slotCount()));
        for (std::size_t i = 0; i < jobs.size(); i += step) {
            if (stop_.stop_requested()) {
                throw Cancelled{};
            }
            const std::vector<core::SimulationJob> part(
                jobs.begin() + static_cast<std::ptrdiff_t>(i),
                jobs.begin() + static_cast<std::ptrdiff_t>(std::min(jobs.size(), i + step)));
            std::vector<core::RunFeatures> r = inner_.run(part, stop_);
            if (stop_.stop_requested()) {
                throw Cancelled{};
            }
            for (auto& f : r) {
                out.push_back(std::move(f));
            }
            done_(static_cast<int>(out.size()), static_cast<int>(jobs.size()));
        }
        return out;
    }
    std::string describe() const override { return inner_.describe(); }
    int slotCount() const override { return inner_.slotCount(); }

private:
    core::SimulationPool& inner_;
    std::stop_token stop_;
    std::function<void(int, int)> done_;
};
} // namespace

EvaluationJob::EvaluationJob(QString folder, int runs, std::uint64_t seed, int threads, QObject* parent)
    : BackgroundJob(parent), folder_(std::move(folder)), runs_(runs), seed_(seed), threads_(threads) {
}

EvaluationJob::~EvaluationJob() {
    stopAndWait();
}

void EvaluationJob::work(std::stop_token stop) {
    try {
        const core::RunFolder folder(folder_.toStdString());
        const core::Mission mission = folder.mission();
        const core::DesignResult recorded = folder.result();
        core::LocalSimulationPool local(threads_);
        SteppedPool pool(local, stop, [this](int done, int total) {
            post([this, done, total] { emit progressed(done, total); });
        });
        core::EvaluationSettings settings;
        settings.runs = runs_;
        settings.seed = seed_;
        settings.threads = threads_;
        SeedScores scores = SeedScores::of(
            core::evaluate(pool, pool.addMission(mission), mission, recorded.controller, settings));
        finish(true, QString(),
               [this, scores = std::move(scores)]() mutable { result_ = std::move(scores); });
    } catch (const Cancelled&) {
        finish(false, tr("cancelled"));
    } catch (const std::exception& e) {
        finish(false, QString::fromUtf8(e.what()));
    }
}

} // namespace dtf::ui

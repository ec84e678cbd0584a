// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/SimulationPool.h"

#include "base/CpuTime.h"
#include "core/control/ControllerFile.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>

namespace dtf::core {

namespace {
double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

RunFeatures simulateJob(const Mission& mission, const sim::Arena& arena,
                        const ControllerDescription& controller, std::uint64_t seed) {
    return MissionRun(mission, arena).features(controller, seed);
}

/// A caller's batch while it waits: the workers hand its jobs out in order and write each result in its
/// own place, so the order of completion changes nothing. It is among the waiting while it has jobs not
/// handed out.
struct LocalSimulationPool::Batch {
    const std::vector<SimulationJob>* jobs = nullptr;
    std::vector<MissionRun*> runs; ///< each job's mission
    std::vector<RunFeatures>* out = nullptr;
    int rank = 0;
    std::uint64_t order = 0;
    std::stop_token stop;
    std::size_t next = 0; ///< the next job to hand out
    std::size_t done = 0; ///< jobs finished or left out
    std::exception_ptr failure;
    std::condition_variable finished;
};

LocalSimulationPool::LocalSimulationPool(int threads)
    : threads_(threads > 0 ? threads : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()))),
      born_(seconds()) {
    for (int t = 0; t < threads_; ++t) {
        workers_.emplace_back([this] { work(); });
    }
}

LocalSimulationPool::~LocalSimulationPool() {
    {
        const std::lock_guard lock(mutex_);
        closing_ = true;
    }
    jobsWaiting_.notify_all();
    workers_.clear(); // joins
}

int LocalSimulationPool::addMission(const Mission& mission) {
    auto run = std::make_unique<MissionRun>(mission); // built outside the lock: it takes a while
    const std::lock_guard lock(mutex_);
    missions_.push_back(std::move(run));
    return static_cast<int>(missions_.size()) - 1;
}

std::vector<RunFeatures> LocalSimulationPool::run(const std::vector<SimulationJob>& jobs,
                                                  std::stop_token stop) {
    return runRanked(jobs, 0, std::move(stop));
}

LocalSimulationPool::Batch* LocalSimulationPool::nextBatch() {
    for (auto it = waiting_.begin(); it != waiting_.end();) {
        Batch* b = *it;
        if (!b->failure && !b->stop.stop_requested()) {
            return b;
        }
        // Nothing more to hand out of it: what is not begun is left out, as a cancel or an error wants.
        b->done += b->jobs->size() - b->next;
        b->next = b->jobs->size();
        it = waiting_.erase(it);
        if (b->done == b->jobs->size()) {
            b->finished.notify_all();
        }
    }
    return nullptr;
}

std::vector<RunFeatures> LocalSimulationPool::runRanked(const std::vector<SimulationJob>& jobs, int rank,
                                                        std::stop_token stop) {
    std::vector<RunFeatures> out(jobs.size());
    if (jobs.empty()) {
        return out;
    }
    Batch b;
    b.jobs = &jobs;
    b.out = &out;
    b.rank = rank;
    b.stop = std::move(stop);
    std::unique_lock lock(mutex_);
    for (const SimulationJob& j : jobs) {
        if (j.mission < 0 || j.mission >= static_cast<int>(missions_.size())) {
            throw std::out_of_range("simulation job for unknown mission " + std::to_string(j.mission));
        }
        b.runs.push_back(missions_[static_cast<std::size_t>(j.mission)].get());
    }
    b.order = batches_++;
    const auto place = std::upper_bound(waiting_.begin(), waiting_.end(), &b, [](Batch* x, Batch* y) {
        return x->rank != y->rank ? x->rank < y->rank : x->order < y->order;
    });
    waiting_.insert(place, &b);
    jobsWaiting_.notify_all();
    b.finished.wait(lock, [&] { return b.done == jobs.size(); });
    if (b.failure) {
        std::rethrow_exception(b.failure);
    }
    return out;
}

void LocalSimulationPool::work() {
    std::unique_lock lock(mutex_);
    while (true) {
        Batch* b = nullptr;
        jobsWaiting_.wait(lock, [&] { return closing_ || (b = nextBatch()) != nullptr; });
        if (b == nullptr) {
            return; // closing, and nothing waits (a pool is closed only when no caller is in run())
        }
        const std::size_t i = b->next++;
        if (b->next == b->jobs->size()) { // its caller may return as soon as the last result is in
            waiting_.erase(std::find(waiting_.begin(), waiting_.end(), b));
        }
        lock.unlock();
        const double t0 = seconds();
        const double cpu0 = base::threadCpuSeconds();
        std::exception_ptr failure;
        try {
            (*b->out)[i] = b->runs[i]->features((*b->jobs)[i].controller, (*b->jobs)[i].seed);
        } catch (...) {
            failure = std::current_exception();
        }
        const double cpu = base::threadCpuSeconds() - cpu0;
        const double wall = seconds() - t0;
        lock.lock();
        busySeconds_ += wall;
        cpuSeconds_[b->rank] += cpu;
        if (failure && !b->failure) {
            b->failure = failure;
        }
        if (++b->done == b->jobs->size()) {
            b->finished.notify_all();
        } else if (b->failure) {
            nextBatch(); // leaves out the rest of the failed batch, and wakes its caller once all are in
        }
    }
}

std::string LocalSimulationPool::describe() const {
    return std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads");
}

SlotUsage LocalSimulationPool::usage() const {
    const std::lock_guard lock(mutex_);
    return {threads_, seconds() - born_, busySeconds_};
}

double LocalSimulationPool::cpuSecondsOf(int rank) const {
    const std::lock_guard lock(mutex_);
    const auto it = cpuSeconds_.find(rank);
    return it == cpuSeconds_.end() ? 0.0 : it->second;
}

} // namespace dtf::core

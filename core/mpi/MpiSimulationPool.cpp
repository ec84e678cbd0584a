// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mpi/MpiSimulationPool.h"

#include "core/mpi/MpiMessage.h"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <list>
#include <stdexcept>
#include <thread>

namespace dtf::core {

namespace {
using enum MpiMessage::Tag;

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Waits for a message without spinning: a blocking MPI receive polls a core at 100 %, which on a
/// machine with as many ranks as cores would take it from the simulations.
MPI_Status waitFor(int source, int tag, const std::function<bool()>& interrupted = {}) {
    MPI_Status status{};
    int flag = 0;
    while (true) {
        MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
        if (flag) {
            return status;
        }
        if (interrupted && interrupted()) {
            status.MPI_TAG = -1;
            return status;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
}

std::string receiveText(const MPI_Status& status) {
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string text(static_cast<std::size_t>(count), '\0');
    MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return text;
}

std::vector<double> receiveNumbers(const MPI_Status& status) {
    int count = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &count);
    std::vector<double> v(static_cast<std::size_t>(count));
    MPI_Recv(v.data(), count, MPI_DOUBLE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return v;
}

void sendText(const std::string& text, int to, int tag) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

bool launchedByMpi() {
    // mpirun (OpenMPI, MPICH) and Slurm's srun set these in every rank's environment.
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
        if (std::getenv(v) != nullptr) {
            return true;
        }
    }
    return false;
}
} // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
    if (!launchedByMpi()) {
        return;
    }
    int provided = 0;
    // Serialized: rank 0 may run a design on a thread other than main() (the desktop program does).
    MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
    active_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    if (active_) {
        MPI_Finalize();
    }
}

int MpiSession::serve() {
    MPI_Status status = waitFor(0, kGreeting);
    int threads = 0;
    try {
        threads = MpiMessage::helloThreads(receiveText(status), "rank 0");
    } catch (const MpiMessageError& e) {
        // Rank 0 of another build: it is told why, and tells every rank to stop.
        sendText(e.what(), 0, kError);
        waitFor(0, kStop);
        MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        return 2;
    }
    LocalSimulationPool pool(threads);
    sendText(MpiMessage::ready(pool.threads()), 0, kGreeting);
    // Rank 0 keeps two chunks out per rank: each runs on a thread of its own over the pool, so the pool's
    // threads go on with the second while the first's last job ends. Every MPI call holds `mpi`.
    std::mutex mpi;
    double reported = 0.0; // the pool's busy seconds already reported (under mpi)
    struct Running {
        std::thread thread;
        std::atomic<bool> done{false};
    };
    std::list<Running> chunks;
    const auto reap = [&chunks](bool all) {
        for (auto it = chunks.begin(); it != chunks.end();) {
            if (all || it->done) {
                it->thread.join();
                it = chunks.erase(it);
            } else {
                ++it;
            }
        }
    };
    int missions = 0;
    while (true) {
        int flag = 0;
        while (!flag) {
            {
                const std::lock_guard lock(mpi);
                MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
            }
            if (!flag) {
                reap(false);
                // While a chunk runs, the next one is not needed at once (rank 0 keeps two out): probing
                // less often leaves the core to the simulations (mpirun binds a rank to one core).
                std::this_thread::sleep_for(std::chrono::microseconds(chunks.empty() ? 100 : 1000));
            }
        }
        if (status.MPI_TAG == kStop) {
            reap(true);
            MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return 0;
        }
        const double arrived = now();
        std::string text;
        {
            const std::lock_guard lock(mpi);
            text = receiveText(status);
        }
        try {
            if (status.MPI_TAG == kMission) {
                const auto [id, mission] = MpiMessage::missionOf(text, "rank 0");
                if (id != missions) {
                    throw std::runtime_error("mission " + std::to_string(id) + " arrived where mission " +
                                             std::to_string(missions) + " was due");
                }
                pool.addMission(mission);
                ++missions;
                continue;
            }
            std::vector<std::size_t> indices;
            std::vector<SimulationJob> jobs;
            for (auto& [index, job] : MpiMessage::jobsOf(text, "rank 0")) {
                indices.push_back(index);
                jobs.push_back(std::move(job));
            }
            const double unpacked = now();
            Running& r = chunks.emplace_back();
            r.thread = std::thread([&, &done = r.done, indices = std::move(indices), jobs = std::move(jobs),
                                    before = unpacked - arrived] {
                std::string error;
                std::vector<double> out;
                try {
                    const std::vector<RunFeatures> features = pool.run(jobs);
                    const double simulated = now();
                    // With this rank's own time on the chunk outside the simulations (receive, unpack,
                    // pack), and the pool's simulating time since the last report.
                    out = MpiMessage::results(indices, features, 0.0, 0.0);
                    out[out.size() - 2] = before + (now() - simulated);
                } catch (const std::exception& e) {
                    error = e.what();
                }
                {
                    const std::lock_guard lock(mpi);
                    if (error.empty()) {
                        const double busy = pool.usage().busySeconds;
                        out.back() = busy - reported;
                        reported = busy;
                        MPI_Send(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, 0, kResults,
                                 MPI_COMM_WORLD);
                    } else {
                        sendText(error, 0, kError);
                    }
                }
                done = true;
            });
        } catch (const std::exception& e) {
            const std::lock_guard lock(mpi);
            sendText(e.what(), 0, kError);
        }
    }
}

/// A caller's batch while it waits for its results.
struct MpiSimulationPool::Batch {
    const std::vector<SimulationJob>* jobs = nullptr;
    std::vector<std::string> texts; ///< each job as the wire carries it (MpiMessage::job)
    std::vector<RunFeatures>* out = nullptr;
    int rank = 0;
    std::uint64_t order = 0;
    std::size_t next = 0; ///< the next job to send
    std::size_t done = 0; ///< results in
    std::string failure;
    std::condition_variable finished;
};

/// A message sent without blocking (a chunk of jobs, a mission): its text lives until the send completes.
struct MpiSimulationPool::Chunk {
    std::string text;
    MPI_Request request{};
};

MpiSimulationPool::MpiSimulationPool(const MpiSession& session, int threadsPerRank)
    : workers_(session.size() - 1), threadsPerRank_(threadsPerRank), born_(now()) {
    if (session.rank() != 0 || workers_ < 1) {
        throw std::logic_error("an MPI pool lives on rank 0 of a job of two ranks or more");
    }
    const std::string hello = MpiMessage::hello(threadsPerRank);
    for (int w = 1; w <= workers_; ++w) {
        sendText(hello, w, kGreeting);
    }
    // Every rank answers before any is judged, so that all of them are waiting for the stop when one is
    // of another build.
    int total = 0;
    std::string refused;
    for (int w = 1; w <= workers_; ++w) {
        const MPI_Status status = waitFor(w, MPI_ANY_TAG);
        const std::string answer = receiveText(status);
        const std::string from = "MPI rank " + std::to_string(w);
        try {
            if (status.MPI_TAG == kError) {
                throw MpiMessageError(from + ": " + answer);
            }
            total += MpiMessage::readyThreads(answer, from);
        } catch (const MpiMessageError& e) {
            if (refused.empty()) {
                refused = e.what();
            }
        }
    }
    if (!refused.empty()) {
        for (int w = 1; w <= workers_; ++w) {
            MPI_Send(nullptr, 0, MPI_CHAR, w, kStop, MPI_COMM_WORLD);
        }
        throw MpiMessageError(refused);
    }
    threadsPerRank_ = total / workers_;
    born_ = now();
    dispatcher_ = std::thread([this] { dispatch(); });
}

MpiSimulationPool::~MpiSimulationPool() {
    {
        const std::lock_guard lock(mutex_);
        closing_ = true;
    }
    wake_.notify_all();
    dispatcher_.join();
    for (int w = 1; w <= workers_; ++w) {
        MPI_Send(nullptr, 0, MPI_CHAR, w, kStop, MPI_COMM_WORLD);
    }
}

int MpiSimulationPool::addMission(const Mission& mission) {
    const std::lock_guard lock(mutex_);
    refuseWhenBroken();
    // Numbered under the lock, and sent before any job queued after it (dispatch sends missions first).
    missionTexts_.push_back(MpiMessage::mission(missions_, mission));
    wake_.notify_all();
    return missions_++;
}

std::vector<RunFeatures> MpiSimulationPool::run(const std::vector<SimulationJob>& jobs,
                                                std::stop_token stop) {
    return runRanked(jobs, 0, std::move(stop));
}

std::vector<RunFeatures> MpiSimulationPool::runRanked(const std::vector<SimulationJob>& jobs, int rank,
                                                      std::stop_token) {
    std::vector<RunFeatures> out(jobs.size());
    if (jobs.empty()) {
        return out;
    }
    Batch b;
    b.jobs = &jobs;
    // Serialised here, on the caller's thread (one per open design), before the lock: rank 0's one
    // dispatcher then only joins texts, and serialising a controller was most of its cost per job.
    b.texts.reserve(jobs.size());
    for (const SimulationJob& j : jobs) {
        b.texts.push_back(MpiMessage::job(j));
    }
    b.out = &out;
    b.rank = rank;
    std::unique_lock lock(mutex_);
    refuseWhenBroken();
    b.order = batches_++;
    const auto place = std::upper_bound(waiting_.begin(), waiting_.end(), &b, [](Batch* x, Batch* y) {
        return x->rank != y->rank ? x->rank < y->rank : x->order < y->order;
    });
    waiting_.insert(place, &b);
    open_.push_back(&b);
    wake_.notify_all();
    b.finished.wait(lock, [&] { return b.done == jobs.size() || !b.failure.empty(); });
    open_.erase(std::find(open_.begin(), open_.end(), &b));
    if (!b.failure.empty()) {
        throw std::runtime_error(b.failure);
    }
    return out;
}

std::vector<std::pair<std::size_t, const std::string*>> MpiSimulationPool::takeJobs(std::size_t count) {
    std::vector<std::pair<std::size_t, const std::string*>> taken;
    while (taken.size() < count && !waiting_.empty()) {
        Batch* b = waiting_.front();
        const std::size_t i = b->next++;
        out_[numbered_] = {b, i};
        taken.emplace_back(numbered_++, &b->texts[i]);
        if (b->next == b->jobs->size()) {
            waiting_.erase(waiting_.begin());
        }
    }
    return taken;
}

void MpiSimulationPool::breakDown(const std::string& why) {
    if (broken_.empty()) {
        broken_ = why;
    }
    for (Batch* b : open_) {
        b->failure = why;
        b->finished.notify_all();
    }
    waiting_.clear();
    out_.clear();
}

void MpiSimulationPool::dispatch() {
    std::vector<int> inFlight(static_cast<std::size_t>(workers_) + 1, 0);
    std::list<Chunk> sending; // sent without blocking: a second chunk for a rank still busy with its
                              // first would otherwise wait until that rank next calls MPI
    const std::size_t chunk = static_cast<std::size_t>(std::max(1, threadsPerRank_));
    std::unique_lock lock(mutex_);
    while (true) {
        const bool outstanding = !out_.empty();
        if (closing_ && !outstanding && waiting_.empty()) {
            break;
        }
        if (!outstanding && waiting_.empty() && missionTexts_.empty()) {
            wake_.wait(lock);
            continue;
        }
        // Missions first: a job queued after its mission's addMission then always follows it.
        std::vector<std::string> missions = std::move(missionTexts_);
        missionTexts_.clear();
        std::vector<std::pair<int, std::vector<std::pair<std::size_t, const std::string*>>>> chunks;
        if (broken_.empty()) {
            for (int round = 0; round < 2; ++round) {
                for (int w = 1; w <= workers_ && !waiting_.empty(); ++w) {
                    if (inFlight[static_cast<std::size_t>(w)] <= round) {
                        chunks.emplace_back(w, takeJobs(chunk));
                        ++inFlight[static_cast<std::size_t>(w)];
                    }
                }
            }
        }
        lock.unlock();
        const double t0 = now();
        // Without blocking, as the chunks: a worker may be sending results at the same time, and would
        // wait for this thread to receive them.
        for (const std::string& m : missions) {
            for (int w = 1; w <= workers_; ++w) {
                Chunk& c = sending.emplace_back();
                c.text = m;
                MPI_Isend(c.text.data(), static_cast<int>(c.text.size()), MPI_CHAR, w, kMission,
                          MPI_COMM_WORLD, &c.request);
            }
        }
        for (auto& [w, jobs] : chunks) {
            Chunk& c = sending.emplace_back();
            c.text = MpiMessage::jobs(jobs);
            MPI_Isend(c.text.data(), static_cast<int>(c.text.size()), MPI_CHAR, w, kJobs, MPI_COMM_WORLD,
                      &c.request);
        }
        // Rank 0's own work is what it sends and receives; waiting (the tests and probes, which an
        // oversubscribed OpenMPI turns into yields of the core) is not counted.
        double busy = now() - t0;
        for (auto it = sending.begin(); it != sending.end();) {
            int complete = 0;
            MPI_Test(&it->request, &complete, MPI_STATUS_IGNORE);
            it = complete ? sending.erase(it) : std::next(it);
        }
        MPI_Status status{};
        int flag = 0;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
        if (!flag) {
            lock.lock();
            overhead_ += busy;
            std::function<bool()> interrupted = interrupted_;
            lock.unlock();
            if (outstanding && interrupted && interrupted()) {
                lock.lock();
                std::string ranks;
                for (int w = 1; w <= workers_; ++w) {
                    if (inFlight[static_cast<std::size_t>(w)] > 0) {
                        ranks += (ranks.empty() ? "" : ", ") + std::to_string(w);
                    }
                }
                breakDown("stopped while waiting for MPI rank(s) " + ranks +
                          " (when mpirun stops a job, a rank has died: its message names it)");
                continue;
            }
            if (chunks.empty() && missions.empty()) {
                std::this_thread::sleep_for(std::chrono::microseconds(100));
            }
            lock.lock();
            continue;
        }
        const double t1 = now();
        const std::string from = "MPI rank " + std::to_string(status.MPI_SOURCE);
        std::string error;
        MpiMessage::Results results;
        if (status.MPI_TAG == kError) {
            error = from + ": " + receiveText(status);
        } else if (status.MPI_TAG != kResults) {
            error = "unexpected MPI message, tag " + std::to_string(status.MPI_TAG) + " from " + from;
        } else {
            try {
                results = MpiMessage::resultsOf(receiveNumbers(status), from);
            } catch (const MpiMessageError& e) {
                error = e.what();
            }
        }
        busy += now() - t1;
        lock.lock();
        overhead_ += busy;
        --inFlight[static_cast<std::size_t>(status.MPI_SOURCE)];
        if (!error.empty()) {
            breakDown(error);
            continue;
        }
        workerOverhead_ += results.overheadSeconds;
        simulating_ += results.simulatingSeconds;
        const double each =
            results.simulatingSeconds / static_cast<double>(std::max<std::size_t>(1, results.runs.size()));
        for (auto& [number, features] : results.runs) {
            const auto it = out_.find(number);
            if (it == out_.end()) {
                breakDown(from + " sent the results of job " + std::to_string(number) +
                          ", which it was not given");
                break;
            }
            Batch* b = it->second.first;
            (*b->out)[it->second.second] = std::move(features);
            cpuSeconds_[b->rank] += each;
            out_.erase(it);
            ++jobs_;
            if (++b->done == b->jobs->size()) {
                b->finished.notify_all();
            }
        }
    }
    lock.unlock();
    // Every chunk's results are in (or the pool broke down): what is still being sent is waited for.
    for (Chunk& c : sending) {
        MPI_Wait(&c.request, MPI_STATUS_IGNORE);
    }
}

void MpiSimulationPool::refuseWhenBroken() const {
    if (!broken_.empty()) {
        throw std::runtime_error("the MPI pool takes no more work after an earlier error (" + broken_ + ")");
    }
}

void MpiSimulationPool::setInterruption(std::function<bool()> f) {
    const std::lock_guard lock(mutex_);
    interrupted_ = std::move(f);
}

SlotUsage MpiSimulationPool::usage() const {
    const std::lock_guard lock(mutex_);
    return {workers_ * threadsPerRank_, now() - born_, simulating_};
}

double MpiSimulationPool::cpuSecondsOf(int rank) const {
    const std::lock_guard lock(mutex_);
    const auto it = cpuSeconds_.find(rank);
    return it == cpuSeconds_.end() ? 0.0 : it->second;
}

double MpiSimulationPool::overheadSeconds() const {
    const std::lock_guard lock(mutex_);
    return overhead_;
}

double MpiSimulationPool::workerOverheadSeconds() const {
    const std::lock_guard lock(mutex_);
    return workerOverhead_;
}

long long MpiSimulationPool::jobsRun() const {
    const std::lock_guard lock(mutex_);
    return jobs_;
}

std::string MpiSimulationPool::describe() const {
    return "MPI: " + std::to_string(workers_) + " worker rank" + (workers_ == 1 ? "" : "s") + " x " +
           std::to_string(threadsPerRank_) + (threadsPerRank_ == 1 ? " thread" : " threads");
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mpi/MpiSimulationPool.h"

#include "core/mpi/MpiMessage.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <deque>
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
    int missions = 0;
    while (true) {
        status = waitFor(0, MPI_ANY_TAG);
        if (status.MPI_TAG == kStop) {
            MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return 0;
        }
        const double arrived = now();
        const std::string text = receiveText(status);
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
            const std::vector<RunFeatures> features = pool.run(jobs);
            const double simulated = now();
            // With this rank's own time on the chunk outside the simulations (receive, unpack, pack).
            std::vector<double> out = MpiMessage::results(indices, features, 0.0);
            out.back() = (unpacked - arrived) + (now() - simulated);
            MPI_Send(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, 0, kResults, MPI_COMM_WORLD);
        } catch (const std::exception& e) {
            sendText(e.what(), 0, kError);
        }
    }
}

MpiSimulationPool::MpiSimulationPool(const MpiSession& session, int threadsPerRank)
    : workers_(session.size() - 1), threadsPerRank_(threadsPerRank) {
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
}

MpiSimulationPool::~MpiSimulationPool() {
    for (int w = 1; w <= workers_; ++w) {
        MPI_Send(nullptr, 0, MPI_CHAR, w, kStop, MPI_COMM_WORLD);
    }
}

int MpiSimulationPool::addMission(const Mission& mission) {
    refuseWhenBroken();
    const double t0 = now();
    const std::string text = MpiMessage::mission(missions_, mission);
    for (int w = 1; w <= workers_; ++w) {
        sendText(text, w, kMission);
    }
    overhead_ += now() - t0;
    return missions_++;
}

std::vector<RunFeatures> MpiSimulationPool::run(const std::vector<SimulationJob>& jobs,
                                                std::stop_token stop) {
    refuseWhenBroken();
    try {
        return runBatch(jobs, stop);
    } catch (const std::exception& e) {
        // Chunks of this batch may still be out on the ranks, and their results would arrive in a later
        // batch's place: after an error the pool takes no more work.
        broken_ = e.what();
        throw;
    }
}

void MpiSimulationPool::refuseWhenBroken() const {
    if (!broken_.empty()) {
        throw std::runtime_error("the MPI pool takes no more work after an earlier error (" + broken_ + ")");
    }
}

std::vector<RunFeatures> MpiSimulationPool::runBatch(const std::vector<SimulationJob>& jobs,
                                                     std::stop_token) {
    std::vector<RunFeatures> out(jobs.size());
    // Chunks of a rank's thread count, two in flight per rank so that none waits for the next.
    const std::size_t chunk = static_cast<std::size_t>(std::max(1, threadsPerRank_));
    std::size_t next = 0, done = 0;
    std::vector<int> inFlight(static_cast<std::size_t>(workers_) + 1, 0);
    double busy = 0.0; // time in MPI calls and (de)serialisation, not waiting
    // Sent without blocking: a second chunk for a rank still busy with its first would otherwise wait
    // until that rank next calls MPI (measured: up to a whole simulation). The texts live until the end.
    std::deque<std::string> texts;
    std::vector<MPI_Request> requests;
    const auto send = [&](int w) {
        const double t0 = now();
        const std::size_t count = std::min(chunk, jobs.size() - next);
        texts.push_back(MpiMessage::jobs(jobs, next, count));
        next += count;
        requests.emplace_back();
        MPI_Isend(texts.back().data(), static_cast<int>(texts.back().size()), MPI_CHAR, w, kJobs,
                  MPI_COMM_WORLD, &requests.back());
        ++inFlight[static_cast<std::size_t>(w)];
        busy += now() - t0;
    };
    for (int round = 0; round < 2; ++round) {
        for (int w = 1; w <= workers_ && next < jobs.size(); ++w) {
            send(w);
        }
    }
    while (done < jobs.size()) {
        const MPI_Status status = waitFor(MPI_ANY_SOURCE, MPI_ANY_TAG, interrupted_);
        if (status.MPI_TAG == -1) {
            std::string ranks;
            for (int w = 1; w <= workers_; ++w) {
                if (inFlight[static_cast<std::size_t>(w)] > 0) {
                    ranks += (ranks.empty() ? "" : ", ") + std::to_string(w);
                }
            }
            throw std::runtime_error("stopped while waiting for MPI rank(s) " + ranks +
                                     " (when mpirun stops a job, a rank has died: its message names it)");
        }
        const double t0 = now();
        if (status.MPI_TAG == kError) {
            throw std::runtime_error("MPI rank " + std::to_string(status.MPI_SOURCE) + ": " +
                                     receiveText(status));
        }
        if (status.MPI_TAG != kResults) {
            throw std::logic_error("unexpected MPI message, tag " + std::to_string(status.MPI_TAG));
        }
        const std::string from = "MPI rank " + std::to_string(status.MPI_SOURCE);
        MpiMessage::Results results = MpiMessage::resultsOf(receiveNumbers(status), from);
        workerOverhead_ += results.overheadSeconds;
        for (auto& [index, features] : results.runs) {
            if (index >= jobs.size() || !out[index].empty()) {
                throw std::runtime_error(from + " sent the results of job " + std::to_string(index) +
                                         ", which it was not given");
            }
            out[index] = std::move(features);
            ++done;
        }
        --inFlight[static_cast<std::size_t>(status.MPI_SOURCE)];
        busy += now() - t0;
        if (next < jobs.size()) {
            send(status.MPI_SOURCE);
        }
    }
    // Every chunk's results are in, so every send has been received: this returns at once.
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    overhead_ += busy;
    jobs_ += static_cast<long long>(jobs.size());
    return out;
}

std::string MpiSimulationPool::describe() const {
    return "MPI: " + std::to_string(workers_) + " worker rank" + (workers_ == 1 ? "" : "s") + " x " +
           std::to_string(threadsPerRank_) + (threadsPerRank_ == 1 ? " thread" : " threads");
}

} // namespace dtf::core

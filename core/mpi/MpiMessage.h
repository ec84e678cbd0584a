// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"
#include "core/mission/Mission.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dtf::core {

/// A message of the MPI wire that this build cannot take; what() is one line naming the sender and why.
class MpiMessageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The MPI wire between rank 0 and the worker ranks (MpiSimulationPool): the one place that defines it.
///
/// Each message is one JSON object (MPI_CHAR) with a header that its receiver checks:
///
///     {"format": "dtf-mpi", "version": 2, "dtf": "0.3.0", "kind": "hello", ...}
///
/// "version" must be this build's kVersion exactly, older or newer: the two ends of a message run one
/// format, so a rank of another build is refused at the greeting, before any simulation, with an error
/// that names both builds ("dtf" is the sender's program version). The kinds, in the order they come:
///
///     rank 0 -> worker  "hello"    {"threads": T}  what rank 0 asks of the worker (0: its cores)
///     worker -> rank 0  "ready"    {"threads": N}  the threads it simulates on
///     rank 0 -> worker  "mission"  {"id": K, "mission": {dtf-mission}, "leadInMachine": {dtf-controller}}
///     rank 0 -> worker  "jobs"     {"jobs": [{"index": I, "mission": K, "seed": S,
///                                             "controller": {dtf-controller}}, ...]}
///
/// Machines travel in one form only, the versioned dtf-controller JSON (ControllerDescription::json): the
/// jobs' controllers, and a mission's lead-in machine, which goes apart from its dtf-mission JSON (whose
/// "leadIn" then has no "controller", MissionFile::LeadInMachine::Apart; "leadInMachine" only with a
/// lead-in). A mission's id K is its place among the missions sent, as MpiSimulationPool numbers them; job
/// index I is the job's number among all the jobs rank 0 has sent (several batches share the ranks, and a
/// chunk may hold jobs of more than one).
///
/// Three messages are not JSON: a worker's results (MPI_DOUBLE, results(); they only ever answer a checked
/// "jobs" message), an error (its text, which any build can read) and the stop (empty). Each kind goes with
/// its MPI tag (Tag), so a rank waits for what is due without reading the others.
class MpiMessage {
public:
    static constexpr std::string_view kFormat = "dtf-mpi";
    static constexpr int kVersion = 2;

    /// The greeting goes both ways ("hello", "ready"); then missions and jobs go out, results or an
    /// error come back; last, the stop.
    enum Tag : int { kGreeting = 1, kMission, kJobs, kResults, kError, kStop };

    static std::string hello(int threads);
    static std::string ready(int threads);
    static std::string mission(int id, const Mission& mission);
    /// One job of a "jobs" message without its number, made by the thread that queues it, so that rank
    /// 0's one dispatcher only joins texts (serialising a controller is most of rank 0's cost per job).
    static std::string job(const SimulationJob& job);
    /// Jobs with their numbers, each as job() made it.
    static std::string jobs(const std::vector<std::pair<std::size_t, const std::string*>>& numbered);
    /// Jobs [first, first + count) of a batch, numbered by their place in it.
    static std::string jobs(const std::vector<SimulationJob>& batch, std::size_t first, std::size_t count);

    /// Readers, each for one kind. `from` names the sender in errors ("rank 0", "MPI rank 2"); a message
    /// that is not this build's, or not of the kind, throws MpiMessageError.
    static int helloThreads(const std::string& text, const std::string& from);
    static int readyThreads(const std::string& text, const std::string& from);
    static std::pair<int, Mission> missionOf(const std::string& text, const std::string& from);
    static std::vector<std::pair<std::size_t, SimulationJob>> jobsOf(const std::string& text,
                                                                     const std::string& from);

    /// A worker's results: per job its index, its number of sub-missions and each feature vector's
    /// length and values; then the worker's own time on the chunk outside the simulations and, last, the
    /// thread-seconds its simulations took (seconds both).
    static std::vector<double> results(const std::vector<std::size_t>& indices,
                                       const std::vector<RunFeatures>& features, double overheadSeconds,
                                       double simulatingSeconds);
    struct Results {
        std::vector<std::pair<std::size_t, RunFeatures>> runs; ///< job index, features
        double overheadSeconds = 0.0;
        double simulatingSeconds = 0.0;
    };
    static Results resultsOf(const std::vector<double>& numbers, const std::string& from);
};

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/ExperimentLog.h"

#include "base/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace dtf::core {

namespace {
double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

ExperimentLog::ExperimentLog(std::string path, const TuningSpace& space, const Scenario& scenario)
    : path_(std::move(path)), space_(space), scenario_(scenario) {
}

ExperimentLog::~ExperimentLog() {
    if (log_ != nullptr) {
        std::fclose(log_);
    }
    if (checkpoint_ >= 0) {
        close(checkpoint_);
    }
}

std::vector<Experiment> ExperimentLog::read(const std::string& path) {
    std::vector<Experiment> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) {
            continue;
        }
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(line);
        } catch (const nlohmann::json::exception&) {
            break; // a line cut short by a kill: the log ends before it
        }
        out.push_back({j.at("configuration").get<int>(), j.at("entry").get<int>(),
                       j.at("instance").get<int>(), j.at("seed").get<std::uint64_t>(),
                       j.at("cost").get<double>()});
    }
    return out;
}

std::map<int, std::string> ExperimentLog::readSwitches(const std::string& path) {
    std::map<int, std::string> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.find("\"switches\"") == std::string::npos) {
            continue;
        }
        try {
            const nlohmann::json j = nlohmann::json::parse(line);
            out[j.at("configuration").get<int>()] = j.at("switches").get<std::string>();
        } catch (const nlohmann::json::exception&) {
            break; // a line cut short by a kill: the log ends before it
        }
    }
    return out;
}

std::vector<Experiment> ExperimentLog::resume() {
    const std::vector<Experiment> old = read(path_);
    for (const Experiment& x : old) {
        switchesLogged_ = std::max(switchesLogged_, x.configuration);
    }
    // Keep exactly the complete records (a kill may have cut the last line short).
    std::string kept;
    {
        std::ifstream in(path_);
        std::string line;
        std::size_t n = 0;
        while (n < old.size() && std::getline(in, line)) {
            if (!line.empty()) {
                kept += line + "\n";
                ++n;
                if (line.find("\"switches\"") != std::string::npos) {
                    const nlohmann::json j = nlohmann::json::parse(line);
                    loggedSwitches_[j.at("configuration").get<int>()] = j.at("switches").get<std::string>();
                }
            }
        }
    }
    base::AtomicFile::writeAll(path_, kept);
    logged_ = old.size();
    return old;
}

void ExperimentLog::commit(int iteration, int step, const std::vector<Experiment>& experiments,
                           const std::vector<Configuration>& configurations, const std::vector<int>& elites) {
    // Append what this step added and flush it: from then on a killed process loses none of it.
    if (logged_ < experiments.size()) {
        if (log_ == nullptr && (log_ = std::fopen(path_.c_str(), "a")) == nullptr) {
            throw std::runtime_error(path_ + ": cannot be written");
        }
        for (; logged_ < experiments.size(); ++logged_) {
            const Experiment& x = experiments[logged_];
            // The switches of a configuration go with its first experiment only: formatting them for every
            // one would cost more than the rest of the tuner's work.
            std::string switches;
            if (x.configuration > switchesLogged_) {
                switchesLogged_ = x.configuration;
                switches = ", \"switches\": " +
                           nlohmann::json(space_.commandLine(
                                              configurations[static_cast<std::size_t>(x.configuration - 1)],
                                              scenario_.digits))
                               .dump();
            }
            std::fprintf(log_,
                         "{\"configuration\": %d, \"entry\": %d, \"instance\": %d, \"seed\": %llu, \"cost\": "
                         "%.17g%s}\n",
                         x.configuration, x.entry, x.instance, static_cast<unsigned long long>(x.seed),
                         x.cost, switches.c_str());
        }
        std::fflush(log_);
    }
    // Reaching the disk (against a power cut) is asked for at most once a second, and at the end: a sync
    // per race step would cost more than the race.
    const bool durable = step == 0 || now() - lastSync_ >= 1.0;
    if (durable && log_ != nullptr) {
        fsync(fileno(log_));
    }
    // The checkpoint: how far the run got (the log is the state).
    nlohmann::json checkpoint = {{"format", "dtf-tuning-checkpoint"},
                                 {"version", 1},
                                 {"experiments", logged_},
                                 {"iteration", iteration},
                                 {"raceStep", step},
                                 {"seed", scenario_.seed},
                                 {"budget", scenario_.maxExperiments}};
    const std::string path = path_ + ".checkpoint";
    if (step == 0) {
        for (int e : elites) {
            checkpoint["elites"].push_back(
                {{"id", e},
                 {"commandLine",
                  space_.commandLine(configurations[static_cast<std::size_t>(e - 1)], scenario_.digits)}});
        }
        if (checkpoint_ >= 0) {
            close(checkpoint_);
            checkpoint_ = -1;
        }
        base::AtomicFile::writeAll(path, checkpoint.dump() + "\n");
        if (log_ != nullptr) {
            std::fclose(log_);
            log_ = nullptr;
        }
        lastSync_ = now();
        return;
    }
    constexpr std::size_t kRecord = 256;
    std::string record = checkpoint.dump();
    record.resize(kRecord - 1, ' ');
    record += '\n';
    if (checkpoint_ < 0) {
        base::AtomicFile::writeAll(path, record); // created complete, then overwritten in place
        checkpoint_ = open(path.c_str(), O_WRONLY | O_CLOEXEC);
    }
    if (checkpoint_ < 0 ||
        pwrite(checkpoint_, record.data(), record.size(), 0) != static_cast<ssize_t>(record.size())) {
        throw std::runtime_error(path + ": cannot be written");
    }
    if (durable) {
        fsync(checkpoint_);
        lastSync_ = now();
    }
}

} // namespace dtf::core

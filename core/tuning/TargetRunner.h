// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/IteratedRace.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

class TargetRunnerError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// An external target runner called exactly as irace calls it (docs/iterated-frace.md, "Target runner"): in
/// `execDir`, `runner <configuration id> <instance id> <seed> <instance> <switches of the active
/// parameters>`; standard output and error together must hold one number (a second, a time, is allowed and
/// ignored), the cost to minimise; a non-zero exit status or anything else is an error that names the call.
/// With retries (irace's targetRunnerRetries), a failed call is made again up to that many times before
/// the error stands.
class TargetRunner {
public:
    TargetRunner(std::string runner, std::string execDir, std::vector<std::string> instances,
                 const TuningSpace& space, int digits);

    /// irace's targetRunnerRetries; `note` hears "Retrying (n left): <why>" before each new attempt.
    void setRetries(int retries, std::function<void(const std::string&)> note = {}) {
        retries_ = retries;
        note_ = std::move(note);
    }
    /// Appended to the instance id the runner gets: irace gives its test instances the ids 1t, 2t, ...
    void setInstanceIdSuffix(std::string suffix) { suffix_ = std::move(suffix); }

    /// Thread-safe: each call runs its own process (`note` may be called from several threads).
    double operator()(const Configuration& c, int configurationId, int instance, std::uint64_t seed) const;

    /// The argument list of a call (for messages and tests).
    std::vector<std::string> arguments(const Configuration& c, int configurationId, int instance,
                                       std::uint64_t seed) const;

private:
    std::string runner_;
    std::string execDir_;
    std::vector<std::string> instances_;
    double once(const Configuration& c, int configurationId, int instance, std::uint64_t seed) const;

    const TuningSpace& space_;
    int digits_;
    int retries_ = 0;
    std::function<void(const std::string&)> note_;
    std::string suffix_;
};

} // namespace dtf::core

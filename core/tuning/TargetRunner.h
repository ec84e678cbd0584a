// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/IteratedRace.h"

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
class TargetRunner {
public:
    TargetRunner(std::string runner, std::string execDir, std::vector<std::string> instances,
                 const TuningSpace& space, int digits);

    /// Thread-safe: each call runs its own process.
    double operator()(const Configuration& c, int configurationId, int instance, std::uint64_t seed) const;

    /// The argument list of a call (for messages and tests).
    std::vector<std::string> arguments(const Configuration& c, int configurationId, int instance,
                                       std::uint64_t seed) const;

private:
    std::string runner_;
    std::string execDir_;
    std::vector<std::string> instances_;
    const TuningSpace& space_;
    int digits_;
};

} // namespace dtf::core

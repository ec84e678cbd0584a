// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignCost.h"

#include "base/JsonFile.h"
#include "core/design/RunFolderError.h"

#include <limits>

namespace dtf::core {

void DesignCost::simulate(long long runs, double seconds, double DesignCost::*part) {
    simulations += runs;
    this->*part += static_cast<double>(runs) * seconds;
}

nlohmann::json DesignCost::json() const {
    return {{"format", "dtf-design-cost"},  {"version", 1},
            {"experiments", experiments},   {"simulations", simulations},
            {"raceSeconds", raceSeconds},   {"estimateSeconds", estimateSeconds},
            {"scoreSeconds", scoreSeconds}, {"leadInSeconds", leadInSeconds}};
}

DesignCost DesignCost::fromJson(const nlohmann::json& j, const std::string& file) {
    try {
        const base::JsonField root(j, file);
        base::checkFormatVersion(root, "dtf-design-cost", 1);
        constexpr long long kMost = std::numeric_limits<long long>::max();
        DesignCost c;
        c.experiments = root["experiments"].integer(0, kMost);
        c.simulations = root["simulations"].integer(0, kMost);
        c.raceSeconds = root["raceSeconds"].number();
        c.estimateSeconds = root["estimateSeconds"].number();
        c.scoreSeconds = root["scoreSeconds"].number();
        c.leadInSeconds = root["leadInSeconds"].number();
        return c;
    } catch (const base::JsonFileError& e) {
        throw RunFolderError(e.what());
    }
}

} // namespace dtf::core

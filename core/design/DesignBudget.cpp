// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignBudget.h"

#include <limits>

namespace dtf::core {

DesignBudget DesignBudget::paper() {
    return {};
}

DesignBudget DesignBudget::quick() {
    DesignBudget b;
    b.iterations = 4;
    b.experimentsPerRace = 2'500;
    return b;
}

DesignBudget DesignBudget::smoke() {
    DesignBudget b;
    b.iterations = 2;
    b.experimentsPerRace = 300;
    b.raceIterations = 2;
    b.estimationRuns = 5;
    b.scoreRuns = 5;
    return b;
}

const std::vector<std::string>& DesignBudget::names() {
    static const std::vector<std::string> all{"paper", "quick", "smoke"};
    return all;
}

std::optional<DesignBudget> DesignBudget::named(const std::string& name) {
    if (name == "paper") {
        return paper();
    }
    if (name == "quick") {
        return quick();
    }
    if (name == "smoke") {
        return smoke();
    }
    return std::nullopt;
}

void DesignBudget::writeTo(nlohmann::json& j) const {
    j["iterations"] = iterations;
    j["budget"] = experimentsPerRace;
    j["raceIterations"] = raceIterations;
    j["estimationRuns"] = estimationRuns;
    j["scoreRuns"] = scoreRuns;
}

DesignBudget DesignBudget::readFrom(const base::JsonField& f) {
    constexpr int most = std::numeric_limits<int>::max();
    DesignBudget b;
    b.iterations = f["iterations"].integerIn(0, most);
    b.experimentsPerRace = f["budget"].integer(0, std::numeric_limits<long long>::max() / 2);
    b.raceIterations = f["raceIterations"].integerIn(0, most);
    b.estimationRuns = f["estimationRuns"].integerIn(0, most);
    b.scoreRuns = f["scoreRuns"].integerIn(0, most);
    return b;
}

} // namespace dtf::core

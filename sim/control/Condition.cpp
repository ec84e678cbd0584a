// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/control/Condition.h"

#include <cmath>

namespace dtf::sim {

std::optional<ConditionType> conditionTypeFromId(int id) {
    if ((id >= 0 && id <= 5) || id == 7) {
        return static_cast<ConditionType>(id);
    }
    return std::nullopt;
}

std::string_view conditionName(ConditionType type) {
    switch (type) {
    case ConditionType::BlackFloor:
        return "black-floor";
    case ConditionType::GrayFloor:
        return "gray-floor";
    case ConditionType::WhiteFloor:
        return "white-floor";
    case ConditionType::NeighbourCount:
        return "neighbor-count";
    case ConditionType::InvertedNeighbourCount:
        return "inverted-neighbor-count";
    case ConditionType::FixedProbability:
        return "fixed-probability";
    case ConditionType::ColourDetection:
        return "color-detection";
    }
    return "unknown";
}

namespace {
/// The same condition with beta = 1: its chance is 1 exactly when the floor or colour is there.
Condition withCertainty(Condition c) {
    c.probability = 1.0;
    return c;
}

/// The reference's logistic: 1 / (1 + exp(eta (xi - n))).
double logistic(int neighbours, int threshold, double steepness) {
    return 1.0 / (1.0 + std::exp(steepness * (threshold - neighbours)));
}
} // namespace

double Condition::chance(const ReferenceModel3& rm3) const {
    const double ground = rm3.groundValue();
    switch (type) {
    case ConditionType::BlackFloor:
        return ground <= 0.1 ? probability : 0.0;
    case ConditionType::GrayFloor:
        return ground > 0.1 && ground < 0.95 ? probability : 0.0;
    case ConditionType::WhiteFloor:
        return ground >= 0.95 ? probability : 0.0;
    case ConditionType::NeighbourCount:
        return logistic(rm3.neighbourCount(), threshold, steepness);
    case ConditionType::InvertedNeighbourCount:
        return 1.0 - logistic(rm3.neighbourCount(), threshold, steepness);
    case ConditionType::FixedProbability:
        return probability;
    case ConditionType::ColourDetection:
        return rm3.colourBlobCount(colour) > 0 ? probability : 0.0;
    }
    return 0.0;
}

bool Condition::holds(const ReferenceModel3& rm3, base::RandomGenerator& rng) const {
    switch (type) {
    case ConditionType::BlackFloor:
    case ConditionType::GrayFloor:
    case ConditionType::WhiteFloor:
    case ConditionType::ColourDetection: {
        // Bernoulli(beta) only once the floor or colour is there, as the reference draws.
        return withCertainty(*this).chance(rm3) > 0.0 && rng.bernoulli(probability);
    }
    case ConditionType::NeighbourCount:
    case ConditionType::InvertedNeighbourCount:
    case ConditionType::FixedProbability:
        return rng.bernoulli(chance(rm3));
    }
    return false;
}

} // namespace dtf::sim

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/arena/Colour.h"
#include "sim/robot/ReferenceModel3.h"

#include <optional>
#include <string_view>

namespace dtf::sim {

/// The transition conditions of AutoMoDe, by their command-line ids (docs/model.md, "Conditions").
/// 0-5 are Chocolate's; TuttiFrutti adds 7; 6 is unused.
enum class ConditionType : int {
    BlackFloor = 0,
    GrayFloor = 1,
    WhiteFloor = 2,
    NeighbourCount = 3,
    InvertedNeighbourCount = 4,
    FixedProbability = 5,
    ColourDetection = 7, ///< the reference's ProbColor
};

std::optional<ConditionType> conditionTypeFromId(int id);
/// The paper's name: "black-floor", "neighbor-count", ...
std::string_view conditionName(ConditionType type);

/// One condition with its parameters (only those its type reads are set).
struct Condition {
    ConditionType type = ConditionType::FixedProbability;
    double probability = 0.0;    ///< p (beta), floors, fixed probability, colour detection: 0..1
    int threshold = 0;           ///< p (xi), neighbour counts: 1..10
    double steepness = 0.0;      ///< w (eta), neighbour counts: 0..20
    Colour colour = Colour::Off; ///< l, colour detection: 1..6

    bool operator==(const Condition&) const = default;

    bool readsCamera() const { return type == ConditionType::ColourDetection; }

    /// The probability that the condition holds now, given what RM3 reports.
    double chance(const ReferenceModel3& rm3) const;
    /// Draws whether it holds: one random number, except that the floors and colour detection draw only
    /// once their floor or colour is there, as the reference does.
    bool holds(const ReferenceModel3& rm3, base::RandomGenerator& rng) const;
};

} // namespace dtf::sim

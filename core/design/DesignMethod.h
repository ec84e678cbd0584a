// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dtf::core {

/// The ways of getting control software for a composite mission (docs/model.md, "Design methods").
enum class DesignMethod {
    Mo,     ///< DTF-MO: one PFSM for the whole mission, the race on the weighted sum of both rewards
    TwoSo,  ///< DTF-2SO: one PFSM per sub-mission (own loop, own 60-s mission), joined by the switch
    MoRank, ///< DTF-MO-rank: one PFSM, each sub-mission its own race instance, compared by rank
    Manual, ///< the manual baseline: the hand-made Chocolate machines, joined by the switch
    /// DTF-2SO-seq (ours): DTF-2SO whose second loop starts every experiment where the first loop's
    /// controller leaves the swarm at the switch, not from a uniform start
    TwoSoSeq,
};

/// The command-line name: "mo", "2so", "mo-rank", "manual", "2so-seq".
std::string_view methodKey(DesignMethod m);
/// The paper's name: "DTF-MO", "DTF-2SO", "DTF-MO-rank", "manual"; ours: "DTF-2SO-seq".
std::string_view methodLabel(DesignMethod m);
/// The same, warm-started ones marked: "DTF-2SO-seq (warm)".
std::string methodLabel(DesignMethod m, bool warmStart);
std::optional<DesignMethod> methodFromKey(std::string_view key);
/// Every method, in the order tables list them.
const std::vector<DesignMethod>& allMethods();
/// The way of designing the program recommends: the default of `dtf design` and of the desktop program's
/// method list, and the "ours" of the experiment's tables (README, "Results on the twelve missions").
struct RecommendedMethod {
    DesignMethod method;
    bool warmStart;
};
RecommendedMethod recommendedMethod();

/// Whether the method designs one controller per sub-mission, each in its own apprenticeship loop, and
/// joins them with the switch (DTF-2SO and DTF-2SO-seq).
bool designsPerSubMission(DesignMethod m);

} // namespace dtf::core

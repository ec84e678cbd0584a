// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignMethod.h"

#include <array>

namespace dtf::core {

namespace {
struct Names {
    DesignMethod method;
    std::string_view key;
    std::string_view label;
};
constexpr std::array kNames{
    Names{DesignMethod::Mo, "mo", "DTF-MO"},
    Names{DesignMethod::TwoSo, "2so", "DTF-2SO"},
    Names{DesignMethod::MoRank, "mo-rank", "DTF-MO-rank"},
    Names{DesignMethod::Manual, "manual", "manual"},
    Names{DesignMethod::TwoSoSeq, "2so-seq", "DTF-2SO-seq"},
};
} // namespace

std::string_view methodKey(DesignMethod m) {
    return kNames[static_cast<std::size_t>(m)].key;
}

std::string_view methodLabel(DesignMethod m) {
    return kNames[static_cast<std::size_t>(m)].label;
}

std::string methodLabel(DesignMethod m, bool warmStart) {
    std::string s(methodLabel(m));
    if (warmStart) {
        s += " (warm)";
    }
    return s;
}

std::optional<DesignMethod> methodFromKey(std::string_view key) {
    for (const Names& n : kNames) {
        if (n.key == key) {
            return n.method;
        }
    }
    return std::nullopt;
}

const std::vector<DesignMethod>& allMethods() {
    static const std::vector<DesignMethod> all{DesignMethod::Mo, DesignMethod::TwoSo, DesignMethod::TwoSoSeq,
                                               DesignMethod::MoRank, DesignMethod::Manual};
    return all;
}

RecommendedMethod recommendedMethod() {
    // Chosen on the twelve missions, ten designs each (README, "Results on the twelve missions"):
    // warm-started DTF-2SO-seq has the lowest median on 10 of 12 and is below cold DTF-2SO-seq over the
    // missions together.
    return {DesignMethod::TwoSoSeq, true};
}

bool designsPerSubMission(DesignMethod m) {
    return m == DesignMethod::TwoSo || m == DesignMethod::TwoSoSeq;
}

} // namespace dtf::core

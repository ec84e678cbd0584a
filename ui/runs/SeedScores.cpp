// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/SeedScores.h"

#include "core/features/FeatureMap.h"

#include <cmath>
#include <numeric>

namespace dtf::ui {

namespace {
void spread(SeedScores::Measure& m) {
    const double n = static_cast<double>(m.seeds.size());
    m.mean = std::accumulate(m.seeds.begin(), m.seeds.end(), 0.0) / n;
    double ss = 0.0;
    for (const double v : m.seeds) {
        ss += (v - m.mean) * (v - m.mean);
    }
    m.sd = m.seeds.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0; // the sample's, as R's sd()
    m.box = core::BoxStatistics::of(m.seeds);
}
} // namespace

SeedScores SeedScores::of(core::Evaluation e) {
    SeedScores out;
    const std::size_t subs = e.subMissions.size();
    std::vector<double> sum2(e.runs.size(), 0.0);
    for (std::size_t s = 0; s < subs; ++s) {
        Measure m;
        // Appended piece by piece: GCC 12's -Wrestrict misreads "literal" + std::string at -O3.
        m.name.append(1, 'd')
            .append(std::to_string(s + 1))
            .append(" (")
            .append(e.subMissions[s].label)
            .append(1, ')');
        m.pooled = e.subMissions[s].distance;
        for (std::size_t r = 0; r < e.runs.size(); ++r) {
            const double d = core::featureDistance(e.runs[r][s], e.subMissions[s].target);
            m.seeds.push_back(d);
            sum2[r] += d * d;
        }
        spread(m);
        out.measures.push_back(std::move(m));
    }
    Measure l2;
    l2.name = "L2";
    l2.pooled = e.l2;
    for (const double v : sum2) {
        l2.seeds.push_back(std::sqrt(v));
    }
    spread(l2);
    out.measures.push_back(std::move(l2));
    out.evaluation = std::move(e);
    return out;
}

} // namespace dtf::ui

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/ExperimentReport.h"

#include "base/Median.h"
#include "core/tuning/Statistics.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace dtf::core {

namespace {
std::string label(DesignMethod m) {
    return std::string(methodLabel(m));
}
} // namespace

std::string ExperimentReport::medianTable() const {
    const std::vector<std::string> missions = results_.missions();
    const std::vector<DesignMethod> present = results_.methods();
    // mission -> method -> design number -> L2 (designs of one number share their seed across methods)
    std::map<std::string, std::map<DesignMethod, std::map<int, double>>> l2;
    for (const DesignRecord& d : results_.designs()) {
        l2[d.mission][d.method][d.design] = d.l2;
    }
    const auto median = [](const std::map<int, double>& byDesign) {
        std::vector<double> v;
        for (const auto& [design, x] : byDesign) {
            v.push_back(x);
        }
        return base::median(std::move(v));
    };
    // The paired Wilcoxon signed-rank test over the design numbers both methods have.
    const auto paired = [](const std::map<int, double>& a, const std::map<int, double>& b) {
        std::vector<double> x, y;
        for (const auto& [design, v] : a) {
            if (const auto it = b.find(design); it != b.end()) {
                x.push_back(v);
                y.push_back(it->second);
            }
        }
        return std::pair{x.size(), x.empty() ? WilcoxonResult{} : wilcoxonPaired(x, y)};
    };
    std::string s =
        "median L2 on fresh seeds (designs); lowest: the method of lowest median, and the paired "
        "Wilcoxon signed-rank test against the runner-up over the designs of the same seed "
        "(significant: p < 0.05; the exact p of n pairs cannot go below 2/2^n: 0.0625 with 5, 0.0313 "
        "with 6)\nmission";
    char t[200];
    std::size_t width = 7;
    for (const std::string& m : missions) {
        width = std::max(width, m.size());
    }
    s += std::string(width - 7, ' ');
    for (DesignMethod m : present) {
        std::snprintf(t, sizeof t, " %16s", label(m).c_str());
        s += t;
    }
    s += "   lowest       runner-up       p (pairs)\n";
    for (const std::string& m : missions) {
        s += m + std::string(width - m.size(), ' ');
        std::vector<std::pair<double, DesignMethod>> ranked;
        for (DesignMethod method : present) {
            const auto it = l2[m].find(method);
            if (it == l2[m].end()) {
                std::snprintf(t, sizeof t, " %16s", "-");
            } else {
                const double med = median(it->second);
                ranked.emplace_back(med, method);
                std::snprintf(t, sizeof t, " %11.3f (%2zu)", med, it->second.size());
            }
            s += t;
        }
        std::stable_sort(ranked.begin(), ranked.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        if (ranked.size() >= 2) {
            const auto [n, w] = paired(l2[m][ranked[0].second], l2[m][ranked[1].second]);
            std::snprintf(t, sizeof t, "   %-12s %-12s %6.4f (%zu)%s", label(ranked[0].second).c_str(),
                          label(ranked[1].second).c_str(), w.pValue, n,
                          w.pValue < 0.05 ? " significant" : "");
            s += t;
        }
        s += "\n";
    }
    // How often one method's median is below another's, over the missions that have both.
    const auto count = [&](DesignMethod a, DesignMethod b) {
        int wins = 0, both = 0;
        std::string which;
        for (const std::string& m : missions) {
            const auto ia = l2[m].find(a), ib = l2[m].find(b);
            if (ia == l2[m].end() || ib == l2[m].end()) {
                continue;
            }
            ++both;
            if (median(ia->second) < median(ib->second)) {
                ++wins;
                which += (which.empty() ? "" : " ") + m;
            }
        }
        if (both > 0) {
            std::snprintf(t, sizeof t, "%s below %s: %d of %d missions", label(a).c_str(), label(b).c_str(),
                          wins, both);
            s += std::string(t) + (which.empty() ? "" : " (" + which + ")") + "\n";
        }
    };
    std::vector<DesignMethod> racing;
    for (DesignMethod m : present) {
        if (m != DesignMethod::Manual) {
            racing.push_back(m);
        }
    }
    if (std::find(present.begin(), present.end(), DesignMethod::Manual) != present.end()) {
        for (DesignMethod a : racing) {
            count(a, DesignMethod::Manual);
        }
    }
    for (std::size_t i = 0; i < racing.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            count(racing[i], racing[j]);
        }
    }
    return s;
}

std::string ExperimentReport::costTable() const {
    std::map<DesignMethod, std::vector<DesignCost>> byMethod;
    int unrecorded = 0;
    for (const DesignRecord& d : results_.designs()) {
        if (d.cost) {
            byMethod[d.method].push_back(*d.cost);
        } else {
            ++unrecorded;
        }
    }
    std::string s = "cost per design, median over the designs (simulated: seconds of the swarm's time, 20 "
                    "robots; a design run from start to end)\n";
    char t[200];
    std::snprintf(t, sizeof t, "%-12s %7s %11s %11s %11s %11s %10s %8s %9s\n", "method", "designs",
                  "experiments", "simulations", "simulated", "races", "estimates", "score", "lead-ins");
    s += t;
    double all = 0.0;
    for (DesignMethod m : allMethods()) {
        const auto it = byMethod.find(m);
        if (it == byMethod.end()) {
            continue;
        }
        const std::vector<DesignCost>& costs = it->second;
        const auto med = [&](auto part) {
            std::vector<double> v;
            for (const DesignCost& c : costs) {
                v.push_back(part(c));
            }
            return base::median(std::move(v));
        };
        for (const DesignCost& c : costs) {
            all += c.simulatedSeconds();
        }
        std::snprintf(t, sizeof t, "%-12s %7zu %11.0f %11.0f %11.0f %11.0f %10.0f %8.0f %9.0f\n",
                      label(m).c_str(), costs.size(),
                      med([](const DesignCost& c) { return static_cast<double>(c.experiments); }),
                      med([](const DesignCost& c) { return static_cast<double>(c.simulations); }),
                      med([](const DesignCost& c) { return c.simulatedSeconds(); }),
                      med([](const DesignCost& c) { return c.raceSeconds; }),
                      med([](const DesignCost& c) { return c.estimateSeconds; }),
                      med([](const DesignCost& c) { return c.scoreSeconds; }),
                      med([](const DesignCost& c) { return c.leadInSeconds; }));
        s += t;
    }
    std::snprintf(t, sizeof t, "all designs: %.0f simulated seconds (%.1f days of swarm time)\n", all,
                  all / 86400.0);
    s += t;
    if (unrecorded > 0) {
        s += std::to_string(unrecorded) + " design(s) left out: their folders hold no cost record\n";
    }
    return s;
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/ExperimentReport.h"

#include "base/Median.h"
#include "core/tuning/Statistics.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

namespace dtf::core {

namespace {
using ByDesign = std::map<int, double>; // design number -> L2

double median(const ByDesign& byDesign) {
    std::vector<double> v;
    for (const auto& [design, x] : byDesign) {
        v.push_back(x);
    }
    return base::median(std::move(v));
}

/// The L2 of the design numbers both sides have (designs of one number share their seed), side by side.
std::pair<std::vector<double>, std::vector<double>> pairsOf(const ByDesign& a, const ByDesign& b) {
    std::vector<double> x, y;
    for (const auto& [design, v] : a) {
        if (const auto it = b.find(design); it != b.end()) {
            x.push_back(v);
            y.push_back(it->second);
        }
    }
    return {x, y};
}

/// The paired test over those designs.
std::pair<std::size_t, WilcoxonResult> paired(const ByDesign& a, const ByDesign& b) {
    const auto [x, y] = pairsOf(a, b);
    return {x.size(), x.empty() ? WilcoxonResult{} : wilcoxonPaired(x, y)};
}

std::string format(const char* f, auto... args) {
    char t[256];
    std::snprintf(t, sizeof t, f, args...);
    return t;
}
} // namespace

ExperimentReport::ExperimentReport(const ResultsTable& results) : results_(results) {
    for (const DesignRecord& d : results_.designs()) {
        l2_[d.mission][d.variant()][d.design] = d.l2;
    }
}

const ByDesign* ExperimentReport::of(const std::string& mission, const DesignVariant& v) const {
    const auto m = l2_.find(mission);
    if (m == l2_.end()) {
        return nullptr;
    }
    const auto it = m->second.find(v);
    return it == m->second.end() ? nullptr : &it->second;
}

std::optional<DesignVariant> ExperimentReport::ours() const {
    const RecommendedMethod r = recommendedMethod();
    std::optional<DesignVariant> found;
    std::size_t most = 0;
    for (const DesignVariant& v : results_.variants()) {
        std::size_t n = 0;
        for (const DesignRecord& d : results_.designs()) {
            n += d.variant() == v ? 1 : 0;
        }
        if (v.method == r.method && v.warmStart == r.warmStart && n > most) { // its most-run budget
            found = v;
            most = n;
        }
    }
    return found;
}

std::string ExperimentReport::medianTable() const {
    const std::vector<std::string> missions = results_.missions();
    const std::vector<DesignVariant> present = results_.variants();
    std::string s =
        "median L2 on fresh seeds (designs); lowest: the method of lowest median, and the paired "
        "Wilcoxon signed-rank test against the runner-up over the designs of the same seed, its p "
        "Holm-adjusted over the missions (significant: adjusted p < 0.05)\nmission";
    std::size_t width = 7, column = 11;
    for (const std::string& m : missions) {
        width = std::max(width, m.size());
    }
    for (const DesignVariant& v : present) {
        column = std::max(column, results_.label(v).size());
    }
    s += std::string(width - 7, ' ');
    for (const DesignVariant& v : present) {
        s += format(" %*s", static_cast<int>(column + 5), results_.label(v).c_str());
    }
    s += format("   %-*s %-*s %-11s %s\n", static_cast<int>(column), "lowest", static_cast<int>(column),
                "runner-up", "p (pairs)", "Holm p");
    // The lowest and its runner-up of each mission, and their p, adjusted over the missions together.
    std::vector<std::string> rows;
    std::vector<double> ps;
    std::vector<std::size_t> tested; // rows with a test, in the order of ps
    for (const std::string& m : missions) {
        std::string row = m + std::string(width - m.size(), ' ');
        std::vector<std::pair<double, DesignVariant>> ranked;
        for (const DesignVariant& v : present) {
            if (const ByDesign* d = of(m, v)) {
                ranked.emplace_back(median(*d), v);
                row += format(" %*.3f (%2zu)", static_cast<int>(column), median(*d), d->size());
            } else {
                row += format(" %*s", static_cast<int>(column + 5), "-");
            }
        }
        std::stable_sort(ranked.begin(), ranked.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        if (ranked.size() >= 2) {
            const auto [n, w] = paired(*of(m, ranked[0].second), *of(m, ranked[1].second));
            row += format("   %-*s %-*s %6.4f (%zu)", static_cast<int>(column),
                          results_.label(ranked[0].second).c_str(), static_cast<int>(column),
                          results_.label(ranked[1].second).c_str(), w.pValue, n);
            tested.push_back(rows.size());
            ps.push_back(w.pValue);
        }
        rows.push_back(row);
    }
    const std::vector<double> holm = holmAdjusted(ps);
    for (std::size_t k = 0; k < tested.size(); ++k) {
        rows[tested[k]] += format(" %6.4f%s", holm[k], holm[k] < 0.05 ? " significant" : "");
    }
    for (const std::string& r : rows) {
        s += r + "\n";
    }
    // How often one method's median is below another's, over the missions that have both: every racing
    // method against the manual baseline, and against each racing method listed before it.
    const auto count = [&](const DesignVariant& a, const DesignVariant& b) {
        int wins = 0, both = 0;
        std::string which;
        for (const std::string& m : missions) {
            const ByDesign *da = of(m, a), *db = of(m, b);
            if (da == nullptr || db == nullptr) {
                continue;
            }
            ++both;
            if (median(*da) < median(*db)) {
                ++wins;
                which += (which.empty() ? "" : " ") + m;
            }
        }
        if (both > 0) {
            s += format("%s below %s: %d of %d missions", results_.label(a).c_str(),
                        results_.label(b).c_str(), wins, both) +
                 (which.empty() ? "" : " (" + which + ")") + "\n";
        }
    };
    std::vector<DesignVariant> racing, manual;
    for (const DesignVariant& v : present) {
        (v.method == DesignMethod::Manual ? manual : racing).push_back(v);
    }
    for (const DesignVariant& b : manual) {
        for (const DesignVariant& a : racing) {
            count(a, b);
        }
    }
    for (std::size_t i = 0; i < racing.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            count(racing[i], racing[j]);
        }
    }
    return s + comparisons();
}

std::vector<ExperimentReport::Comparison> ExperimentReport::comparisonsOfOurs() const {
    const std::optional<DesignVariant> mine = ours();
    if (!mine) {
        return {};
    }
    std::vector<Comparison> out;
    for (const DesignVariant& other : results_.variants()) {
        if (other == *mine) {
            continue;
        }
        Comparison c;
        c.other = other;
        std::vector<double> ps;
        std::vector<std::vector<double>> differences; // a stratum per mission
        std::size_t below = 0;
        for (const std::string& m : results_.missions()) {
            const ByDesign *a = of(m, *mine), *b = of(m, other);
            if (a == nullptr || b == nullptr) {
                continue;
            }
            const auto [x, y] = pairsOf(*a, *b);
            if (x.empty()) {
                continue;
            }
            const WilcoxonResult w = wilcoxonPaired(x, y);
            c.rows.push_back({m, x.size(), w, 0.0, median(*a), median(*b)});
            ps.push_back(w.pValue);
            differences.emplace_back();
            for (std::size_t k = 0; k < x.size(); ++k) {
                differences.back().push_back(x[k] - y[k]);
                below += x[k] < y[k] ? 1 : 0;
            }
        }
        if (c.rows.empty()) {
            continue;
        }
        const std::vector<double> holm = holmAdjusted(ps);
        for (std::size_t k = 0; k < c.rows.size(); ++k) {
            c.rows[k].holm = holm[k];
        }
        // The missions together, each ranked on its own: a shift of one direction over the missions, which
        // ten pairs of one mission cannot show, shows here, and a mission of large L2 weighs no more than
        // one of small.
        if (c.rows.size() > 1) {
            c.pooled = signedRankStratified(differences);
            c.pooledBelow = below;
        }
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<std::string> ExperimentReport::Comparison::significantly(bool lower) const {
    std::vector<std::string> missions;
    for (const Row& r : rows) {
        if (r.holm < 0.05 && (r.w.pseudoMedian < 0) == lower) {
            missions.push_back(r.mission);
        }
    }
    return missions;
}

std::size_t ExperimentReport::Comparison::missionsWithMedian(bool lower) const {
    return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [lower](const Row& r) {
        return lower ? r.mine < r.theirs : r.mine > r.theirs;
    }));
}

std::string ExperimentReport::comparisons() const {
    std::string s;
    for (const Comparison& c : comparisonsOfOurs()) {
        s += "\n";
        s += results_.label(*ours()) + " against " + results_.label(c.other) +
             ": shift = the Hodges-Lehmann estimate of its L2 minus the other's over the designs of the same "
             "seed (negative: lower), with its 95 % interval; p: the paired Wilcoxon signed-rank test; Holm: "
             "p adjusted over these missions\n";
        std::size_t width = 7;
        for (const Comparison::Row& r : c.rows) {
            width = std::max(width, r.mission.size());
        }
        s += format("%-*s %5s %8s %20s %8s %8s\n", static_cast<int>(width), "mission", "pairs", "shift",
                    "95 % interval", "p", "Holm p");
        for (const Comparison::Row& r : c.rows) {
            s += format("%-*s %5zu %8.3f   [%7.3f, %7.3f] %8.4f %8.4f%s\n", static_cast<int>(width),
                        r.mission.c_str(), r.pairs, r.w.pseudoMedian, r.w.shiftLow, r.w.shiftHigh, r.w.pValue,
                        r.holm, r.holm < 0.05 ? (r.w.pseudoMedian < 0 ? " lower" : " higher") : "");
        }
        const auto listed = [](const std::vector<std::string>& missions) {
            std::string list;
            for (const std::string& m : missions) {
                list += (list.empty() ? " (" : " ") + m;
            }
            return list.empty() ? list : list + ")";
        };
        const std::vector<std::string> lower = c.significantly(true), higher = c.significantly(false);
        s += format("median lower on %zu of %zu missions, significantly (Holm p < 0.05) on %zu",
                    c.missionsWithMedian(true), c.rows.size(), lower.size()) +
             listed(lower) +
             format("; median higher on %zu, significantly on %zu", c.missionsWithMedian(false),
                    higher.size()) +
             listed(higher) + "\n";
        if (c.pooled) {
            s += format(
                "all %zu missions in one test (signed-rank, stratified by mission): %zu pairs, %zu lower, "
                "p %.2g (not adjusted)\n",
                c.rows.size(), c.pooled->pairs, c.pooledBelow, c.pooled->pValue);
        }
    }
    return s;
}

std::string ExperimentReport::markdown() const {
    const std::vector<std::string> missions = results_.missions();
    const std::vector<DesignVariant> present = results_.variants();
    std::string s =
        "Median L2 on fresh seeds (lower is better); bold: the lowest of the mission.\n\n| mission |";
    std::string rule = "| --- |";
    for (const DesignVariant& v : present) {
        s += " ";
        s += results_.label(v) + " |";
        rule += " ---: |";
    }
    s += "\n";
    s += rule + "\n";
    std::set<std::size_t> counts;
    for (const std::string& m : missions) {
        double lowest = std::numeric_limits<double>::infinity();
        for (const DesignVariant& v : present) {
            if (const ByDesign* d = of(m, v)) {
                lowest = std::min(lowest, median(*d));
                counts.insert(d->size());
            }
        }
        s += "| ";
        s += m + " |";
        for (const DesignVariant& v : present) {
            const ByDesign* d = of(m, v);
            s += d == nullptr           ? std::string(" - |")
                 : median(*d) == lowest ? format(" **%.3f** |", median(*d))
                                        : format(" %.3f |", median(*d));
        }
        s += "\n";
    }
    if (counts.size() > 1) {
        s += "\nThe missions and methods do not all have the same number of designs (from " +
             std::to_string(*counts.begin()) + " to " + std::to_string(*counts.rbegin()) + ").\n";
    } else if (counts.size() == 1) {
        s += "\nEvery median over " + std::to_string(*counts.begin()) + " designs.\n";
    }
    const std::vector<Comparison> all = comparisonsOfOurs();
    if (all.empty()) {
        return s;
    }
    const std::string mine = results_.label(*ours());
    s += "\nEach cell: the Hodges-Lehmann shift of " + mine +
         "'s L2 minus the other's over the designs of the same seed (negative: lower), its 95 % interval, "
         "and the paired Wilcoxon signed-rank p, Holm-adjusted over the missions (bold below 0.05). All "
         "missions: the signed-rank test stratified by mission (each mission's pairs ranked on their own), "
         "its p not adjusted. Lower, higher: on how many missions " +
         mine +
         "'s median is lower (higher) than the other's, and in brackets on how many significantly.\n\n| "
         "mission |";
    rule = "| --- |";
    for (const Comparison& c : all) {
        s += " ";
        s += mine + " against " + results_.label(c.other) + " |";
        rule += " ---: |";
    }
    s += "\n";
    s += rule + "\n";
    for (const std::string& m : missions) {
        s += "| ";
        s += m + " |";
        for (const Comparison& c : all) {
            const auto r = std::find_if(c.rows.begin(), c.rows.end(),
                                        [&m](const Comparison::Row& row) { return row.mission == m; });
            s += r == c.rows.end()
                     ? std::string(" - |")
                     : format(" %.3f [%.3f, %.3f], ", r->w.pseudoMedian, r->w.shiftLow, r->w.shiftHigh) +
                           format(r->holm < 0.05 ? "**%.4f**" : "%.4f", r->holm) + " |";
        }
        s += "\n";
    }
    s += "| all missions |";
    for (const Comparison& c : all) {
        s += c.pooled ? format(" %zu of %zu pairs lower, p %.2g |", c.pooledBelow, c.pooled->pairs,
                               c.pooled->pValue)
                      : std::string(" - |");
    }
    s += "\n| lower |";
    for (const Comparison& c : all) {
        s += format(" %zu of %zu (%zu) |", c.missionsWithMedian(true), c.rows.size(),
                    c.significantly(true).size());
    }
    s += "\n| higher |";
    for (const Comparison& c : all) {
        s += format(" %zu of %zu (%zu) |", c.missionsWithMedian(false), c.rows.size(),
                    c.significantly(false).size());
    }
    return s + "\n";
}

std::string ExperimentReport::costTable() const {
    std::map<DesignVariant, std::vector<DesignCost>> byVariant;
    int unrecorded = 0;
    for (const DesignRecord& d : results_.designs()) {
        if (d.cost) {
            byVariant[d.variant()].push_back(*d.cost);
        } else {
            ++unrecorded;
        }
    }
    std::size_t column = 12;
    for (const auto& [v, costs] : byVariant) {
        column = std::max(column, results_.label(v).size());
    }
    std::string s = "cost per design, median over the designs (simulated: seconds of the swarm's time, 20 "
                    "robots; a design run from start to end)\n";
    s += format("%-*s %7s %11s %11s %11s %11s %10s %8s %9s\n", static_cast<int>(column), "method", "designs",
                "experiments", "simulations", "simulated", "races", "estimates", "score", "lead-ins");
    double all = 0.0;
    for (const auto& [v, costs] : byVariant) {
        const auto med = [&](auto part) {
            std::vector<double> values;
            for (const DesignCost& c : costs) {
                values.push_back(part(c));
            }
            return base::median(std::move(values));
        };
        for (const DesignCost& c : costs) {
            all += c.simulatedSeconds();
        }
        s += format("%-*s %7zu %11.0f %11.0f %11.0f %11.0f %10.0f %8.0f %9.0f\n", static_cast<int>(column),
                    results_.label(v).c_str(), costs.size(),
                    med([](const DesignCost& c) { return static_cast<double>(c.experiments); }),
                    med([](const DesignCost& c) { return static_cast<double>(c.simulations); }),
                    med([](const DesignCost& c) { return c.simulatedSeconds(); }),
                    med([](const DesignCost& c) { return c.raceSeconds; }),
                    med([](const DesignCost& c) { return c.estimateSeconds; }),
                    med([](const DesignCost& c) { return c.scoreSeconds; }),
                    med([](const DesignCost& c) { return c.leadInSeconds; }));
    }
    s += format("all designs: %.0f simulated seconds (%.1f days of swarm time)\n", all, all / 86400.0);
    if (unrecorded > 0) {
        s += std::to_string(unrecorded) + " design(s) left out: their folders hold no cost record\n";
    }
    return s;
}

} // namespace dtf::core

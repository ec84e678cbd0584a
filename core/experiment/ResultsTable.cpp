// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/ResultsTable.h"

#include "base/JsonFile.h"
#include "core/design/RunFolder.h"
#include "core/experiment/ExperimentProtocol.h"
#include "core/features/FeatureMap.h"
#include "core/mission/MissionFile.h"
#include "core/mission/MissionIdentity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace dtf::core {

namespace fs = std::filesystem;

namespace {
constexpr const char* kFormat = "dtf-experiment-results";

double quantile7(const std::vector<double>& sorted, double p) {
    const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::vector<double> numbers(const base::JsonField& f) {
    std::vector<double> out;
    for (std::size_t i = 0; i < f.size(); ++i) {
        out.push_back(f[i].number());
    }
    return out;
}

std::vector<std::string> strings(const base::JsonField& f) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < f.size(); ++i) {
        out.push_back(f[i].string());
    }
    return out;
}

/// What makes two runs the same design: the mission, the method and everything that decides its result.
std::string sameDesignKey(const std::string& identity, const DesignSettings& s, const DesignResult& r) {
    nlohmann::json key = s.json();
    key.erase("mission"); // the file it came from does not decide the design; its content does
    key.erase("baselineFolder");
    key["identity"] = identity;
    if (s.method == DesignMethod::Manual) {
        key["machines"] = r.controller.json(); // what the baseline folder held
    }
    return key.dump();
}
} // namespace

bool DesignVariant::operator<(const DesignVariant& o) const {
    const auto rank = [](DesignMethod m) {
        const auto& all = allMethods();
        return std::find(all.begin(), all.end(), m) - all.begin();
    };
    const auto tie = [&rank](const DesignVariant& v) {
        return std::tuple(rank(v.method), v.warmStart, v.budget.experimentsPerRace, v.budget.iterations,
                          v.budget.raceIterations, v.budget.estimationRuns, v.budget.scoreRuns);
    };
    return tie(*this) < tie(o);
}

DesignVariant DesignRecord::variant() const {
    DesignVariant v{method, warmStart, budget};
    if (method == DesignMethod::Manual) { // it scores, nothing more
        v.budget = DesignBudget{0, 0, 0, 0, budget.scoreRuns};
    }
    return v;
}

std::vector<std::vector<double>> DesignRecord::keptWeights() const {
    std::vector<std::vector<double>> out;
    for (const auto& [loop, iteration] : best) {
        const IterationRecord* kept = nullptr;
        const IterationRecord* last = nullptr;
        for (const IterationRecord& it : iterations) {
            if (it.loop != loop || it.weights.empty()) {
                continue;
            }
            if (it.iteration == iteration) {
                kept = &it;
            }
            if (last == nullptr || it.iteration > last->iteration) {
                last = &it;
            }
        }
        if (const IterationRecord* w = kept != nullptr ? kept : last) {
            out.insert(out.end(), w->weights.begin(), w->weights.end());
        }
    }
    return out;
}

BoxStatistics BoxStatistics::of(std::vector<double> values) {
    BoxStatistics s;
    s.n = static_cast<int>(values.size());
    if (values.empty()) {
        return s;
    }
    std::sort(values.begin(), values.end());
    s.q1 = quantile7(values, 0.25);
    s.median = quantile7(values, 0.5);
    s.q3 = quantile7(values, 0.75);
    const double iqr = s.q3 - s.q1;
    s.lowerWhisker = s.q1;
    s.upperWhisker = s.q3;
    for (double v : values) {
        if (v < s.q1 - 1.5 * iqr || v > s.q3 + 1.5 * iqr) {
            s.outliers.push_back(v);
        } else {
            s.lowerWhisker = std::min(s.lowerWhisker, v);
            s.upperWhisker = std::max(s.upperWhisker, v);
        }
    }
    const double half = 1.58 * iqr / std::sqrt(static_cast<double>(s.n));
    s.notchLow = s.median - half;
    s.notchHigh = s.median + half;
    return s;
}

ResultsTable ResultsTable::fromRuns(const std::string& root, const std::string& base,
                                    const std::string& bundledMissions) {
    return fromRuns(std::vector<std::string>{root}, base, bundledMissions);
}

ResultsTable ResultsTable::fromRuns(const std::vector<std::string>& roots, const std::string& base,
                                    const std::string& bundledMissions) {
    ResultsTable t;
    t.folder_ = fs::absolute(base).lexically_normal().string();
    std::map<std::string, std::string> seen;    // same-design key -> the folder counted
    std::map<std::string, std::size_t> groupOf; // identity -> group
    std::vector<std::size_t> groupOfDesign;
    std::vector<RunFolder> folders;
    for (const std::string& root : roots) {
        for (RunFolder& f : RunFolder::under(root)) {
            folders.push_back(std::move(f));
        }
    }
    for (const RunFolder& f : folders) {
        if (!f.finished()) {
            continue;
        }
        const std::string rel = fs::relative(f.path(), base).string();
        try {
            const DesignSettings s = f.settings();
            const Mission m = f.mission();
            const DesignResult r = f.result();
            const std::string identity = missionIdentity(m);
            const auto [it, added] = seen.try_emplace(sameDesignKey(identity, s, r), rel);
            if (!added) {
                t.warnings_.push_back("the same design twice, counted once: " + it->second + " and " + rel +
                                      " (same mission, method, budget and seed)");
                continue;
            }
            const auto [g, newGroup] = groupOf.try_emplace(identity, t.groups_.size());
            if (newGroup) {
                t.groups_.push_back(
                    {m.name, m.name, identity, FeatureMap::labels(m.floor, Mission::kRobots)});
            }
            DesignRecord d;
            d.method = s.method;
            d.design = static_cast<int>(r.seed);
            d.warmStart = s.warmStart;
            d.budget = s.budget;
            d.folder = rel;
            d.subMissions = r.score.subMissions;
            d.distances = r.score.distances;
            d.l2 = r.score.l2;
            d.iterations = f.iterations();
            for (const KeptIteration& b : r.best) {
                d.best.emplace_back(b.loop, b.iteration);
            }
            d.cost = f.cost();
            d.timing = f.timing();
            d.simulatorModel = f.simulatorModel();
            t.designs_.push_back(std::move(d));
            groupOfDesign.push_back(g->second);
        } catch (const std::runtime_error& e) {
            t.warnings_.push_back(rel + ": left out: " + e.what());
        }
    }
    // Designs of two simulator models behave as two simulators' designs would: they are listed together
    // only with a warning that says so.
    std::map<int, int> models;
    for (const DesignRecord& d : t.designs_) {
        ++models[d.simulatorModel];
    }
    if (models.size() > 1) {
        std::string counts;
        for (const auto& [model, n] : models) {
            counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " of model " + std::to_string(model);
        }
        t.warnings_.push_back("designs of more than one simulator model are pooled here (" + counts +
                              "): a difference between them may be the simulator's, not the method's");
    }
    // Labels: per name, the bundled mission of that name (or else the first found) keeps the name, and
    // every other mission of that name is "NAME (edited k)".
    std::map<std::string, std::vector<std::size_t>> byName;
    for (std::size_t g = 0; g < t.groups_.size(); ++g) {
        byName[t.groups_[g].name].push_back(g);
    }
    for (auto& [name, groups] : byName) {
        std::size_t plain = groups.front();
        const fs::path bundled = fs::path(bundledMissions) / (name + ".json");
        if (!bundledMissions.empty() && fs::exists(bundled)) {
            try {
                const std::string id = missionIdentity(MissionFile::load(bundled.string()));
                for (std::size_t g : groups) {
                    if (t.groups_[g].identity == id) {
                        plain = g;
                    }
                }
            } catch (const MissionFileError&) { // no bundled mission to compare with
            }
        }
        int k = 0;
        for (std::size_t g : groups) {
            if (g != plain) {
                t.groups_[g].label = name + " (edited " + std::to_string(++k) + ")";
            }
        }
    }
    for (std::size_t n = 0; n < t.designs_.size(); ++n) {
        t.designs_[n].mission = t.groups_[groupOfDesign[n]].label;
    }
    return t;
}

ResultsTable ResultsTable::load(const std::string& path, const std::string& bundledMissions) {
    if (!fs::exists(path)) {
        throw ResultsError(path + ": no such folder or file");
    }
    if (fs::is_directory(path)) {
        // An experiment (its runs/), or a folder of run folders: read from the runs themselves, which
        // results.json only repeats.
        const fs::path runs = fs::path(path) / "runs";
        ResultsTable t = fromRuns(fs::is_directory(runs) ? runs.string() : path, path, bundledMissions);
        if (t.designs_.empty()) {
            throw ResultsError(path + ": holds no finished design (neither an experiment's runs nor run "
                                      "folders)");
        }
        return t;
    }
    nlohmann::json j;
    try {
        j = base::loadJson(path);
    } catch (const base::JsonFileError& e) {
        throw ResultsError(e.what());
    }
    ResultsTable t = fromJson(j, path);
    t.folder_ = fs::absolute(path).parent_path().string();
    return t;
}

ResultsTable ResultsTable::load(const std::vector<std::string>& paths, const std::string& bundledMissions) {
    if (paths.size() == 1) {
        return load(paths[0], bundledMissions);
    }
    std::vector<std::string> roots;
    for (const std::string& path : paths) {
        if (!fs::is_directory(path)) {
            throw ResultsError(path + ": not a folder (several results are read from their run folders)");
        }
        const fs::path runs = fs::path(path) / "runs";
        roots.push_back(fs::is_directory(runs) ? runs.string() : path);
    }
    ResultsTable t = fromRuns(roots, ".", bundledMissions);
    if (t.designs_.empty()) {
        throw ResultsError("none of the folders holds a finished design");
    }
    return t;
}

ResultsTable ResultsTable::fromJson(const nlohmann::json& j, const std::string& source) {
    ResultsTable t;
    try {
        const base::JsonField root(j, source);
        const bool first = !root.has("format"); // version 1 had none, and knew missions by name only
        if (!first) {
            base::checkFormatVersion(root, kFormat, kVersion);
            const base::JsonField groups = root["missions"];
            for (std::size_t i = 0; i < groups.size(); ++i) {
                MissionGroup g;
                g.label = groups[i]["label"].string();
                g.name = groups[i]["name"].string();
                g.identity = groups[i]["identity"].string();
                g.featureLabels = strings(groups[i]["featureLabels"]);
                t.groups_.push_back(std::move(g));
            }
            t.warnings_ = strings(root["warnings"]);
        }
        const base::JsonField designs = root["designs"];
        for (std::size_t i = 0; i < designs.size(); ++i) {
            const base::JsonField d = designs[i];
            DesignRecord r;
            r.mission = d["mission"].string();
            const std::string key = d["method"].string();
            const auto method = methodFromKey(key);
            if (!method) {
                d["method"].fail("unknown method \"" + key + "\"");
            }
            r.method = *method;
            r.design = d["design"].integerIn(0, std::numeric_limits<int>::max());
            r.folder = d.optionalString("folder");
            const base::JsonField score = d["score"];
            r.l2 = score["l2"].number();
            r.distances = numbers(score["distances"]);
            if (score.has("subMissions")) {
                r.subMissions = strings(score["subMissions"]);
            }
            if (const auto its = d.optional("iterations")) {
                for (std::size_t k = 0; k < its->size(); ++k) {
                    r.iterations.push_back(IterationRecord::fromJson((*its)[k]));
                }
            }
            if (const auto best = d.optional("best")) {
                for (std::size_t k = 0; k < best->size(); ++k) {
                    r.best.emplace_back((*best)[k]["loop"].integerIn(1, 1000),
                                        (*best)[k]["iteration"].integerIn(0, 1'000'000));
                }
            }
            if (!first) {
                r.warmStart = d["warmStart"].boolean();
                r.budget = DesignBudget::readFrom(d["budget"]);
                if (d.has("cost") && !d["cost"].raw().is_null()) {
                    r.cost = DesignCost::fromJson(d["cost"].raw(), source + ": " + d["cost"].path());
                }
            }
            if (first && !t.group(r.mission)) {
                t.groups_.push_back({r.mission, r.mission, {}, {}});
            } else if (!first && !t.group(r.mission)) {
                d["mission"].fail("names no mission of /missions");
            }
            t.designs_.push_back(std::move(r));
        }
    } catch (const base::JsonFileError& e) {
        throw ResultsError(e.what());
    } catch (const std::runtime_error& e) { // a cost record's error
        throw ResultsError(e.what());
    }
    return t;
}

nlohmann::json ResultsTable::json() const {
    nlohmann::json groups = nlohmann::json::array();
    for (const MissionGroup& g : groups_) {
        groups.push_back({{"label", g.label},
                          {"name", g.name},
                          {"identity", g.identity},
                          {"featureLabels", g.featureLabels}});
    }
    nlohmann::json designs = nlohmann::json::array();
    for (const DesignRecord& d : designs_) {
        nlohmann::json its = nlohmann::json::array();
        for (const IterationRecord& it : d.iterations) {
            its.push_back(it.json());
        }
        nlohmann::json best = nlohmann::json::array();
        for (const auto& [loop, iteration] : d.best) {
            best.push_back({{"loop", loop}, {"iteration", iteration}});
        }
        nlohmann::json budget = nlohmann::json::object();
        d.budget.writeTo(budget);
        designs.push_back(
            {{"mission", d.mission},
             {"method", std::string(methodKey(d.method))},
             {"design", d.design},
             {"warmStart", d.warmStart},
             {"budget", budget},
             {"folder", d.folder},
             {"score", {{"subMissions", d.subMissions}, {"distances", d.distances}, {"l2", d.l2}}},
             {"best", best},
             {"iterations", its},
             {"cost", d.cost ? d.cost->json() : nlohmann::json()}});
    }
    return {{"format", kFormat},
            {"version", kVersion},
            {"missions", groups},
            {"warnings", warnings_},
            {"designs", designs}};
}

ResultsTable ResultsTable::only(const std::vector<std::string>& missions) const {
    ResultsTable t;
    t.folder_ = folder_;
    t.warnings_ = warnings_;
    const auto wanted = [&missions](const std::string& label) {
        return std::find(missions.begin(), missions.end(), label) != missions.end();
    };
    for (const MissionGroup& g : groups_) {
        if (wanted(g.label)) {
            t.groups_.push_back(g);
        }
    }
    for (const DesignRecord& d : designs_) {
        if (wanted(d.mission)) {
            t.designs_.push_back(d);
        }
    }
    return t;
}

std::string ResultsTable::csv() const {
    constexpr int kFeatures = 80;
    std::string s = "mission,method,design,row,loop,iteration,d1,d2,l2,t1,t2";
    for (int k = 1; k <= 2; ++k) {
        for (int i = 1; i <= kFeatures; ++i) {
            s += ",w" + std::to_string(k) + "_" + std::to_string(i);
        }
    }
    s += "\n";
    const auto number = [](double v) {
        char t[32];
        std::snprintf(t, sizeof t, "%.9g", v);
        return std::string(t);
    };
    for (const DesignRecord& d : designs_) {
        // The variant's key, not the method's alone: a table of cold and warm designs (or of two budgets)
        // would otherwise give two rows the same mission, method and design number.
        const std::string head = d.mission + "," + key(d.variant()) + "," + std::to_string(d.design) + ",";
        std::string row = head + "final,,,";
        for (std::size_t k = 0; k < 2; ++k) {
            row += (k < d.distances.size() ? number(d.distances[k]) : "") + ",";
        }
        row += number(d.l2) + ",,";
        row += std::string(2 * kFeatures, ',');
        s += row + "\n";
        const bool twoLoops = designsPerSubMission(d.method);
        for (const IterationRecord& it : d.iterations) {
            // Which sub-mission columns this iteration's vectors go in.
            const std::size_t first = twoLoops ? static_cast<std::size_t>(it.loop - 1) : 0;
            std::string dcol[2], tcol[2], wcol[2];
            for (std::size_t k = 0; k < it.distances.size() && first + k <= 1; ++k) {
                dcol[first + k] = number(it.distances[k]);
                if (k < it.margins.size()) {
                    tcol[first + k] = number(it.margins[k]);
                }
            }
            for (std::size_t k = 0; k < it.weights.size() && first + k <= 1; ++k) {
                for (double w : it.weights[k]) {
                    wcol[first + k] += ',';
                    wcol[first + k] += number(w);
                }
            }
            for (std::string& w : wcol) {
                if (w.empty()) {
                    w = std::string(kFeatures, ',');
                }
            }
            s += head + "iteration," + std::to_string(it.loop) + "," + std::to_string(it.iteration) + "," +
                 dcol[0] + "," + dcol[1] + "," + (twoLoops ? "" : number(it.l2)) + "," + tcol[0] + "," +
                 tcol[1] + wcol[0] + wcol[1] + "\n";
        }
    }
    return s;
}

std::vector<std::string> ResultsTable::missions() const {
    std::set<std::string> labels;
    for (const DesignRecord& d : designs_) {
        labels.insert(d.mission);
    }
    std::vector<std::string> out;
    for (const std::string& m : ProtocolPreset::paperMissions()) {
        if (labels.erase(m) != 0) {
            out.push_back(m);
        }
    }
    out.insert(out.end(), labels.begin(), labels.end());
    return out;
}

const MissionGroup* ResultsTable::group(const std::string& label) const {
    for (const MissionGroup& g : groups_) {
        if (g.label == label) {
            return &g;
        }
    }
    return nullptr;
}

std::vector<DesignVariant> ResultsTable::variants() const {
    std::set<DesignVariant> seen;
    for (const DesignRecord& d : designs_) {
        seen.insert(d.variant());
    }
    return {seen.begin(), seen.end()};
}

bool ResultsTable::severalBudgets() const {
    std::set<std::pair<int, long long>> budgets; // of the racing designs
    for (const DesignRecord& d : designs_) {
        if (d.method != DesignMethod::Manual) {
            budgets.emplace(d.budget.iterations, d.budget.experimentsPerRace);
        }
    }
    return budgets.size() > 1;
}

std::string ResultsTable::label(const DesignVariant& v) const {
    std::string s = methodLabel(v.method, v.warmStart);
    if (v.method != DesignMethod::Manual && severalBudgets()) {
        // 25000 as 25,000 (built digit by digit: GCC 12 warns falsely on std::string::insert here).
        const std::string digits = std::to_string(v.budget.experimentsPerRace);
        std::string n;
        for (std::size_t i = 0; i < digits.size(); ++i) {
            if (i > 0 && (digits.size() - i) % 3 == 0) {
                n += ',';
            }
            n += digits[i];
        }
        s += " (";
        s += std::to_string(v.budget.iterations);
        s += " x ";
        s += n;
        s += ')';
    }
    return s;
}

std::string ResultsTable::key(const DesignVariant& v) const {
    std::string k(methodKey(v.method));
    if (v.warmStart) {
        k += "+warm";
    }
    if (v.method != DesignMethod::Manual && severalBudgets()) {
        k += '+';
        k += std::to_string(v.budget.iterations);
        k += 'x';
        k += std::to_string(v.budget.experimentsPerRace);
    }
    return k;
}

std::vector<const DesignRecord*> ResultsTable::designs(const std::string& mission,
                                                       const DesignVariant& v) const {
    std::vector<const DesignRecord*> out;
    for (const DesignRecord& d : designs_) {
        if (d.mission == mission && d.variant() == v) {
            out.push_back(&d);
        }
    }
    std::stable_sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->design < b->design; });
    return out;
}

std::vector<double> ResultsTable::l2(const std::string& mission, const DesignVariant& v) const {
    std::vector<double> out;
    for (const DesignRecord* d : designs(mission, v)) {
        out.push_back(d->l2);
    }
    return out;
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/ResultsTable.h"

#include "base/JsonFile.h"
#include "core/experiment/ExperimentProtocol.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace dtf::core {

namespace fs = std::filesystem;

IterationRecord IterationRecord::fromJson(const nlohmann::json& j) {
    IterationRecord r;
    r.loop = j.at("loop").get<int>();
    r.iteration = j.at("iteration").get<int>();
    r.weights = j.at("weights").get<std::vector<std::vector<double>>>();
    r.margins = j.at("margins").get<std::vector<double>>();
    r.distances = j.at("distances").get<std::vector<double>>();
    r.l2 = j.at("l2").get<double>();
    return r;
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

namespace {
double quantile7(const std::vector<double>& sorted, double p) {
    const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}
} // namespace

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

ResultsTable ResultsTable::fromJson(const nlohmann::json& j, const std::string& source) {
    ResultsTable t;
    const auto fail = [&source](const std::string& path, const std::string& what) {
        return ResultsError(source + ": " + path + ": " + what);
    };
    if (!j.is_object() || !j.contains("designs") || !j["designs"].is_array()) {
        throw fail("/designs", "missing: not a results file of dtf experiment");
    }
    for (std::size_t i = 0; i < j["designs"].size(); ++i) {
        const nlohmann::json& d = j["designs"][i];
        const std::string at = "/designs/" + std::to_string(i);
        try {
            DesignRecord r;
            r.mission = d.at("mission").get<std::string>();
            const auto method = methodFromKey(d.at("method").get<std::string>());
            if (!method) {
                throw fail(at + "/method", "unknown method '" + d.at("method").get<std::string>() + "'");
            }
            r.method = *method;
            r.design = d.at("design").get<int>();
            r.folder = d.value("folder", "");
            const nlohmann::json& score = d.at("score");
            r.l2 = score.at("l2").get<double>();
            r.distances = score.at("distances").get<std::vector<double>>();
            r.subMissions = score.value("subMissions", std::vector<std::string>{});
            for (const nlohmann::json& it : d.value("iterations", nlohmann::json::array())) {
                r.iterations.push_back(IterationRecord::fromJson(it));
            }
            for (const nlohmann::json& b : d.value("best", nlohmann::json::array())) {
                r.best.emplace_back(b.at("loop").get<int>(), b.at("iteration").get<int>());
            }
            t.designs_.push_back(std::move(r));
        } catch (const nlohmann::json::exception& e) {
            throw fail(at, base::jsonErrorText(e));
        }
    }
    return t;
}

ResultsTable ResultsTable::load(const std::string& path) {
    // A folder, or anything not named *.json, is taken as the experiment folder.
    const bool folder = fs::is_directory(path) || fs::path(path).extension() != ".json";
    const fs::path file = folder ? fs::path(path) / "results.json" : fs::path(path);
    if (folder && !fs::exists(file) && fs::is_directory(path)) {
        // No experiment: a folder of run folders (the desktop program's runs), if it holds finished ones.
        const nlohmann::json runs = ExperimentProtocol::collectRuns(path, path);
        if (!runs["designs"].empty()) {
            ResultsTable t = fromJson(runs, path);
            t.folder_ = fs::absolute(path).string();
            return t;
        }
        throw ResultsError(path + ": holds neither an experiment's results.json nor a finished run");
    }
    std::ifstream in(file);
    if (!in) {
        throw ResultsError(file.string() + ": cannot be read (an experiment folder holds results.json after "
                                           "its first finished design)");
    }
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw ResultsError(file.string() + ": not valid JSON (" + base::jsonErrorText(e) + ")");
    }
    ResultsTable t = fromJson(j, file.string());
    t.folder_ = fs::absolute(file).parent_path().string();
    return t;
}

std::vector<std::string> ResultsTable::missions() const {
    std::set<std::string> seen;
    for (const DesignRecord& d : designs_) {
        seen.insert(d.mission);
    }
    std::vector<std::string> out;
    for (const std::string& m : ProtocolPreset::paperMissions()) {
        if (seen.erase(m) != 0) {
            out.push_back(m);
        }
    }
    out.insert(out.end(), seen.begin(), seen.end());
    return out;
}

std::vector<DesignMethod> ResultsTable::methods() const {
    std::vector<DesignMethod> out;
    for (DesignMethod m : allMethods()) {
        if (std::any_of(designs_.begin(), designs_.end(),
                        [m](const DesignRecord& d) { return d.method == m; })) {
            out.push_back(m);
        }
    }
    return out;
}

std::vector<const DesignRecord*> ResultsTable::designs(const std::string& mission,
                                                       DesignMethod method) const {
    std::vector<const DesignRecord*> out;
    for (const DesignRecord& d : designs_) {
        if (d.mission == mission && d.method == method) {
            out.push_back(&d);
        }
    }
    std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->design < b->design; });
    return out;
}

std::vector<double> ResultsTable::l2(const std::string& mission, DesignMethod method) const {
    std::vector<double> out;
    for (const DesignRecord* d : designs(mission, method)) {
        out.push_back(d->l2);
    }
    return out;
}

} // namespace dtf::core

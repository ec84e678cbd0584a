// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignResult.h"

#include "base/JsonFile.h"
#include "core/control/FsmString.h"
#include "core/design/DesignSeeds.h"
#include "core/design/RunFolderError.h"
#include "core/evaluation/Evaluation.h"

#include <limits>

namespace dtf::core {

namespace {
constexpr const char* kFormat = "dtf-design-result";
constexpr long long kMost = std::numeric_limits<long long>::max();
} // namespace

nlohmann::json DesignResult::json() const {
    nlohmann::json s;
    s["runs"] = score.runs;
    s["seed"] = score.seed;
    s["seeds"] = score.seeds;
    s["subMissions"] = score.subMissions;
    s["distances"] = score.distances;
    s["l2"] = score.l2;
    nlohmann::json kept = nlohmann::json::array();
    for (const KeptIteration& b : best) {
        kept.push_back({{"loop", b.loop},
                        {"iteration", b.iteration},
                        {"l2", b.l2},
                        {"controller", formatFsmString(b.machine)}});
    }
    nlohmann::json r;
    r["format"] = kFormat;
    r["version"] = kVersion;
    r["mission"] = mission;
    r["method"] = std::string(methodKey(method));
    r["methodLabel"] = std::string(methodLabel(method));
    r["seed"] = seed;
    r["iterations"] = iterations;
    r["budget"] = budget;
    r["experiments"] = experiments;
    r["best"] = kept;
    r["controller"] = controller.json();
    r["score"] = s;
    return r;
}

DesignResult DesignResult::fromJson(const nlohmann::json& j, const std::string& source) {
    try {
        const base::JsonField root(j, source);
        const base::FormatVersion v = base::checkFormatVersion(root, kFormat, kVersion);
        DesignResult r;
        r.mission = root["mission"].string();
        const std::string key = root["method"].string();
        const auto m = methodFromKey(key);
        if (!m) {
            root["method"].fail("unknown method \"" + key + "\"");
        }
        r.method = *m;
        r.seed = root["seed"].unsignedInteger();
        r.iterations = root["iterations"].integerIn(0, 1'000'000);
        r.budget = root["budget"].integer(0, kMost);
        r.experiments = root["experiments"].integer(0, kMost);
        const base::JsonField best = root["best"];
        for (std::size_t i = 0; i < best.size(); ++i) {
            KeptIteration k;
            k.loop = best[i]["loop"].integerIn(1, 1000);
            k.iteration = best[i]["iteration"].integerIn(0, 1'000'000);
            k.l2 = best[i]["l2"].number();
            try {
                k.machine = parseFsmString(best[i]["controller"].string());
            } catch (const FsmStringError& e) {
                best[i]["controller"].fail(e.what());
            }
            r.best.push_back(std::move(k));
        }
        try {
            r.controller =
                ControllerDescription::fromJson(root["controller"].raw(), source + ": /controller");
        } catch (const ControllerFileError& e) {
            throw RunFolderError(e.what());
        }
        const base::JsonField s = root["score"];
        r.score.runs = s["runs"].integerIn(1, 1'000'000);
        if (v.major >= 2) {
            r.score.seed = s["seed"].unsignedInteger();
            for (std::size_t k = 0; k < s["seeds"].size(); ++k) {
                r.score.seeds.push_back(s["seeds"][k].unsignedInteger());
            }
        } else { // how every version-1 design scored
            r.score.seed = DesignSeeds::score(r.seed);
            for (int k = 0; k < r.score.runs; ++k) {
                r.score.seeds.push_back(runSeed(r.score.seed, k));
            }
        }
        if (r.score.seeds.size() != static_cast<std::size_t>(r.score.runs)) {
            s["seeds"].fail("must hold one seed per run (" + std::to_string(r.score.runs) + ")");
        }
        for (std::size_t k = 0; k < s["subMissions"].size(); ++k) {
            r.score.subMissions.push_back(s["subMissions"][k].string());
        }
        for (std::size_t k = 0; k < s["distances"].size(); ++k) {
            r.score.distances.push_back(s["distances"][k].number());
        }
        r.score.l2 = s["l2"].number();
        return r;
    } catch (const base::JsonFileError& e) {
        throw RunFolderError(e.what());
    }
}

} // namespace dtf::core

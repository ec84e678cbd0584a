// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/ExperimentProtocol.h"

#include "base/AtomicFile.h"
#include "base/FolderLock.h"
#include "base/Median.h"
#include "base/ReadFile.h"
#include "core/design/DesignCost.h"
#include "core/design/ManualBaseline.h"
#include "core/mission/MissionFile.h"
#include "core/tuning/Statistics.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

namespace dtf::core {

namespace fs = std::filesystem;

const std::vector<std::string>& ProtocolPreset::paperMissions() {
    static const std::vector<std::string> all{"AB", "BA", "CB", "BC", "CD", "DC",
                                              "EA", "AE", "BE", "EB", "DE", "ED"};
    return all;
}

std::optional<ProtocolPreset> ProtocolPreset::named(const std::string& name) {
    const std::optional<DesignBudget> budget = DesignBudget::named(name);
    if (!budget) {
        return std::nullopt;
    }
    ProtocolPreset p;
    p.name = name;
    p.missions = paperMissions();
    p.budget = *budget;
    // paper: 10 designs; quick: 3, about 3.3 hours of DTF-MO and DTF-2SO for the 12 missions on 2 cores;
    // smoke: one per mission and method, a few minutes for all 12.
    p.designs = name == "paper" ? 10 : name == "quick" ? 3 : 1;
    return p;
}

nlohmann::json ProtocolPreset::json() const {
    nlohmann::json methodKeys = nlohmann::json::array();
    for (DesignMethod m : methods) {
        methodKeys.push_back(std::string(methodKey(m)));
    }
    nlohmann::json j = {{"protocol", name}, {"methods", methodKeys}};
    budget.writeTo(j);
    if (warmStart) { // only when on: an experiment folder of before reads as the same settings
        j["warmStart"] = true;
    }
    return j;
}

ExperimentProtocol::ExperimentProtocol(ProtocolPreset preset, std::string missionsFolder, std::string out)
    : preset_(std::move(preset)), missions_(std::move(missionsFolder)), out_(std::move(out)) {
    const fs::path marker = fs::path(out_) / "protocol.json";
    nlohmann::json mine = preset_.json();
    mine["format"] = "dtf-experiment";
    mine["version"] = 1;
    if (fs::exists(marker)) {
        const std::optional<std::string> text = base::readFile(marker.string());
        nlohmann::json theirs = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
        if (theirs != mine) {
            throw std::invalid_argument(out_ + " holds an experiment of other settings (" + marker.string() +
                                        ": protocol " +
                                        (theirs.is_object() ? theirs.value("protocol", "?") : "unreadable") +
                                        "): choose another --out");
        }
    } else if (fs::exists(out_) && !(fs::is_directory(out_) && fs::is_empty(out_))) {
        throw std::invalid_argument(out_ + " exists and holds no experiment: choose another --out");
    }
    for (const std::string& m : preset_.missions) {
        const fs::path file = fs::path(missions_) / (m + ".json");
        if (!fs::exists(file)) {
            throw std::invalid_argument("--missions: no mission " + m + " (" + file.string() +
                                        " is missing)");
        }
    }
    for (int n = 1; n <= preset_.designs; ++n) {
        for (const std::string& m : preset_.missions) {
            for (DesignMethod method : preset_.methods) {
                entries_.push_back({m, method, n,
                                    (fs::path(out_) / "runs" / m / std::string(methodKey(method)) /
                                     ("design-" + std::to_string(n)))
                                        .string()});
            }
        }
    }
    // Every mission and method checked now, so that a setting that cannot work stops the experiment before
    // anything is written, not hours in when its turn comes.
    for (const std::string& m : preset_.missions) {
        const Mission& mission =
            loaded_.emplace(m, MissionFile::load((fs::path(missions_) / (m + ".json")).string()))
                .first->second;
        for (DesignMethod method : preset_.methods) {
            try {
                const DesignSettings s = settingsFor({m, method, 1, {}});
                s.check(mission);
                if (method == DesignMethod::Manual) {
                    baselineFolderFor(mission, s.missionPath);
                }
            } catch (const ControllerFileError& e) {
                throw std::invalid_argument("protocol " + preset_.name + ", manual on " + m + ": " +
                                            e.what());
            } catch (const DesignSettingsError& e) {
                throw std::invalid_argument("protocol " + preset_.name + ", " +
                                            std::string(methodKey(method)) + " on " + m + ": " + e.what());
            }
        }
    }
    std::error_code ec;
    fs::create_directories(out_, ec);
    if (ec) {
        throw std::invalid_argument(out_ + ": cannot create the folder (" + ec.message() + ")");
    }
    base::AtomicFile::writeAll(marker.string(), mine.dump(2) + "\n");
}

DesignSettings ExperimentProtocol::settingsFor(const ExperimentEntry& e) const {
    DesignSettings s;
    s.missionPath = (fs::path(missions_) / (e.mission + ".json")).string();
    s.method = e.method;
    s.budget = preset_.budget;
    s.seed = static_cast<std::uint64_t>(e.design);
    s.warmStart = preset_.warmStart && e.method != DesignMethod::Manual;
    return s;
}

bool ExperimentProtocol::run() {
    // One process at a time works through an experiment folder (each design also locks its own).
    std::optional<base::FolderLock> lock;
    try {
        lock.emplace(out_);
    } catch (const base::FolderLockError& e) {
        throw RunFolderError(e.what());
    }
    int index = 0;
    for (const ExperimentEntry& e : entries_) {
        ++index;
        if (fs::exists(fs::path(e.folder) / "result.json")) {
            // A design finished by a version that kept no cost record gets one now.
            if (!fs::exists(fs::path(e.folder) / DesignCost::kFileName)) {
                DesignCost::record(e.folder);
            }
            continue;
        }
        if (start_) {
            start_(e, index, static_cast<int>(entries_.size()));
        }
        std::optional<DemonstrationDesign> d;
        if (fs::exists(fs::path(e.folder) / "settings.json")) {
            d.emplace(DemonstrationDesign::open(e.folder));
        } else {
            d.emplace(DemonstrationDesign::create(e.folder, settingsFor(e), loaded_.at(e.mission)));
        }
        d->setThreads(threads_);
        d->setPool(pool_);
        d->setStopToken(stop_);
        if (progress_) {
            d->onProgress(progress_);
        }
        if (d->run().is_null()) {
            return false;
        }
        writeResults(out_);
    }
    writeResults(out_);
    return true;
}

nlohmann::json ExperimentProtocol::collect(const std::string& out) {
    const fs::path runs = fs::path(out) / "runs";
    if (!fs::exists(runs)) {
        return {{"designs", nlohmann::json::array()}};
    }
    nlohmann::json all;
    const std::optional<std::string> marker = base::readFile((fs::path(out) / "protocol.json").string());
    all["protocol"] = marker ? nlohmann::json::parse(*marker, nullptr, false) : nlohmann::json();
    all["designs"] = collectRuns(runs.string(), out)["designs"];
    return all;
}

nlohmann::json ExperimentProtocol::collectRuns(const std::string& root, const std::string& base) {
    nlohmann::json designs = nlohmann::json::array();
    std::vector<fs::path> folders;
    for (const auto& f :
         fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied)) {
        if (f.is_regular_file() && f.path().filename() == "result.json") {
            folders.push_back(f.path().parent_path());
        }
    }
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
        const nlohmann::json r = DemonstrationDesign::readResult(folder.string());
        nlohmann::json d;
        d["mission"] = r["mission"];
        d["method"] = r["method"];
        d["design"] = r["seed"];
        d["folder"] = fs::relative(folder, base).string();
        d["score"] = r["score"];
        d["best"] = r["best"];
        nlohmann::json its = nlohmann::json::array();
        for (const nlohmann::json& it : DemonstrationDesign::readIterations(folder.string())) {
            its.push_back({{"loop", it["loop"]},
                           {"iteration", it["iteration"]},
                           {"weights", it["weights"]},
                           {"margins", it["margins"]},
                           {"distances", it["distances"]},
                           {"l2", it["l2"]}});
        }
        d["iterations"] = its;
        designs.push_back(d);
    }
    return {{"designs", designs}};
}

std::string ExperimentProtocol::csv(const nlohmann::json& results) {
    // One row per design ("final": the fresh-seed score) and per apprenticeship iteration ("iteration":
    // what the design saw). DTF-2SO's loop 1 fills the sub-mission-1 columns, loop 2 those of 2.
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
    for (const nlohmann::json& d : results["designs"]) {
        const std::string head = d["mission"].get<std::string>() + "," + d["method"].get<std::string>() +
                                 "," + std::to_string(d["design"].get<long long>()) + ",";
        const nlohmann::json& score = d["score"];
        std::string row = head + "final,,,";
        for (int k = 0; k < 2; ++k) {
            row +=
                (k < static_cast<int>(score["distances"].size()) ? number(score["distances"][k]) : "") + ",";
        }
        row += number(score["l2"]) + ",,";
        row += std::string(2 * kFeatures, ',');
        s += row + "\n";
        for (const nlohmann::json& it : d["iterations"]) {
            const int loop = it["loop"];
            const auto method = methodFromKey(d["method"].get<std::string>());
            const bool twoLoops = method && designsPerSubMission(*method);
            // Which sub-mission columns this iteration's vectors go in.
            const int first = twoLoops ? loop - 1 : 0;
            std::string dcol[2], tcol[2], wcol[2];
            for (std::size_t k = 0; k < it["distances"].size(); ++k) {
                const std::size_t c = static_cast<std::size_t>(first) + k;
                if (c > 1) {
                    break;
                }
                dcol[c] = number(it["distances"][k]);
                if (k < it["margins"].size()) {
                    tcol[c] = number(it["margins"][k]);
                }
            }
            for (std::size_t k = 0; k < it["weights"].size(); ++k) {
                const std::size_t c = static_cast<std::size_t>(first) + k;
                if (c > 1) {
                    break;
                }
                for (const nlohmann::json& w : it["weights"][k]) {
                    wcol[c] += ',';
                    wcol[c] += number(w);
                }
            }
            for (std::string& w : wcol) {
                if (w.empty()) {
                    w = std::string(kFeatures, ',');
                }
            }
            s += head + "iteration," + std::to_string(loop) + "," +
                 std::to_string(it["iteration"].get<int>()) + "," + dcol[0] + "," + dcol[1] + "," +
                 (twoLoops ? "" : number(it["l2"])) + "," + tcol[0] + "," + tcol[1] + wcol[0] + wcol[1] +
                 "\n";
        }
    }
    return s;
}

void ExperimentProtocol::writeResults(const std::string& out) {
    const nlohmann::json r = collect(out);
    base::AtomicFile::writeAll((fs::path(out) / "results.json").string(), r.dump(1) + "\n");
    base::AtomicFile::writeAll((fs::path(out) / "results.csv").string(), csv(r));
}

std::string ExperimentProtocol::medianTable(const nlohmann::json& results) {
    // mission -> method -> design number -> L2 (designs of one number share their seed across methods)
    std::map<std::string, std::map<std::string, std::map<long long, double>>> l2;
    std::vector<std::string> missionOrder;
    for (const nlohmann::json& d : results["designs"]) {
        const std::string m = d["mission"];
        if (!l2.count(m)) {
            missionOrder.push_back(m);
        }
        l2[m][d["method"].get<std::string>()][d["design"].get<long long>()] = d["score"]["l2"].get<double>();
    }
    const auto median = [](const std::map<long long, double>& byDesign) {
        std::vector<double> v;
        for (const auto& [design, x] : byDesign) {
            v.push_back(x);
        }
        return base::median(std::move(v));
    };
    // The paired Wilcoxon signed-rank test over the design numbers both methods have.
    const auto paired = [](const std::map<long long, double>& a, const std::map<long long, double>& b) {
        std::vector<double> x, y;
        for (const auto& [design, v] : a) {
            if (const auto it = b.find(design); it != b.end()) {
                x.push_back(v);
                y.push_back(it->second);
            }
        }
        return std::pair{x.size(), x.empty() ? WilcoxonResult{} : wilcoxonPaired(x, y)};
    };
    const std::vector<DesignMethod>& methods = allMethods();
    std::vector<DesignMethod> present;
    for (DesignMethod m : methods) {
        for (const std::string& mission : missionOrder) {
            if (l2[mission].count(std::string(methodKey(m)))) {
                present.push_back(m);
                break;
            }
        }
    }
    std::string s =
        "median L2 on fresh seeds (designs); lowest: the method of lowest median, and the paired "
        "Wilcoxon signed-rank test against the runner-up over the designs of the same seed "
        "(significant: p < 0.05; the exact p of n pairs cannot go below 2/2^n: 0.0625 with 5, 0.0313 "
        "with 6)\nmission";
    char t[160];
    for (DesignMethod m : present) {
        std::snprintf(t, sizeof t, " %16s", std::string(methodLabel(m)).c_str());
        s += t;
    }
    s += "   lowest       runner-up       p (pairs)\n";
    const auto label = [](const std::string& key) { return std::string(methodLabel(*methodFromKey(key))); };
    for (const std::string& m : missionOrder) {
        std::snprintf(t, sizeof t, "%-7s", m.c_str());
        s += t;
        std::vector<std::pair<double, std::string>> ranked;
        for (DesignMethod method : present) {
            const auto it = l2[m].find(std::string(methodKey(method)));
            if (it == l2[m].end()) {
                std::snprintf(t, sizeof t, " %16s", "-");
            } else {
                const double med = median(it->second);
                ranked.emplace_back(med, it->first);
                std::snprintf(t, sizeof t, " %11.3f (%2zu)", med, it->second.size());
            }
            s += t;
        }
        std::sort(ranked.begin(), ranked.end());
        if (ranked.size() >= 2) {
            const auto [n, w] = paired(l2[m][ranked[0].second], l2[m][ranked[1].second]);
            std::snprintf(t, sizeof t, "   %-12s %-12s %6.4f (%zu)%s", label(ranked[0].second).c_str(),
                          label(ranked[1].second).c_str(), w.pValue, n,
                          w.pValue < 0.05 ? " significant" : "");
            s += t;
        }
        s += "\n";
    }
    // How often one method's median is below another's, for the comparisons the paper and issue 19 make.
    const auto count = [&](DesignMethod a, DesignMethod b) {
        int wins = 0, both = 0;
        std::string which;
        for (const std::string& m : missionOrder) {
            const auto ia = l2[m].find(std::string(methodKey(a))), ib = l2[m].find(std::string(methodKey(b)));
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
            std::snprintf(t, sizeof t, "%s below %s: %d of %d missions", std::string(methodLabel(a)).c_str(),
                          std::string(methodLabel(b)).c_str(), wins, both);
            s += std::string(t) + (which.empty() ? "" : " (" + which + ")") + "\n";
        }
    };
    for (DesignMethod a : {DesignMethod::Mo, DesignMethod::TwoSo, DesignMethod::TwoSoSeq}) {
        count(a, DesignMethod::Manual);
    }
    count(DesignMethod::TwoSoSeq, DesignMethod::TwoSo);
    count(DesignMethod::TwoSoSeq, DesignMethod::Mo);
    return s;
}

std::string ExperimentProtocol::costTable(const nlohmann::json& results, const std::string& out) {
    std::map<std::string, std::vector<DesignCost>> byMethod;
    for (const nlohmann::json& d : results["designs"]) {
        byMethod[d["method"].get<std::string>()].push_back(
            DesignCost::of((fs::path(out) / d["folder"].get<std::string>()).string()));
    }
    std::string s = "cost per design, median over the designs (simulated: seconds of the swarm's time, 20 "
                    "robots; a design run from start to end)\n";
    char t[200];
    std::snprintf(t, sizeof t, "%-12s %7s %11s %11s %11s %11s %10s %8s %9s\n", "method", "designs",
                  "experiments", "simulations", "simulated", "races", "estimates", "score", "lead-ins");
    s += t;
    double all = 0.0;
    for (DesignMethod m : allMethods()) {
        const auto it = byMethod.find(std::string(methodKey(m)));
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
                      std::string(methodLabel(m)).c_str(), costs.size(),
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
    return s + t;
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mpi/MpiMessage.h"

#include "base/JsonFile.h"
#include "core/Version.h"
#include "core/control/ControllerFile.h"
#include "core/mission/MissionFile.h"

#include <nlohmann/json.hpp>

#include <limits>

namespace dtf::core {

namespace {
using nlohmann::json;

constexpr const char* kSameBuild = "run the same build of dtf on every rank";

std::string text(std::string_view kind, json body) {
    body["format"] = std::string(MpiMessage::kFormat);
    body["version"] = MpiMessage::kVersion;
    body["dtf"] = std::string(programVersion());
    body["kind"] = std::string(kind);
    return body.dump();
}

/// The message's JSON once its header says it is this build's message of `kind`.
json checked(const std::string& message, std::string_view kind, const std::string& from) {
    const json j = json::parse(message, nullptr, false); // a discarded value, not an exception
    const auto field = [&j](const char* key) { return j.is_object() && j.contains(key) ? j[key] : json(); };
    if (field("format") != json(std::string(MpiMessage::kFormat))) {
        throw MpiMessageError(from + " sent no dtf-mpi message: it runs another build of dtf (" + kSameBuild +
                              ")");
    }
    if (const json v = field("version"); v != MpiMessage::kVersion) {
        const json dtf = field("dtf");
        throw MpiMessageError(from + " runs another build of dtf: it speaks dtf-mpi version " + v.dump() +
                              " (dtf " + (dtf.is_string() ? dtf.get<std::string>() : "?") +
                              "), this rank version " + std::to_string(MpiMessage::kVersion) + " (dtf " +
                              std::string(programVersion()) + "); " + kSameBuild);
    }
    if (const json k = field("kind"); k != json(std::string(kind))) {
        throw MpiMessageError(from + " sent a " + k.dump() + " message where a \"" + std::string(kind) +
                              "\" message was due");
    }
    return j;
}

/// Reads a checked message's body with the project's field checks; their errors name the message.
template <typename Read>
auto readBody(const std::string& message, std::string_view kind, const std::string& from, const Read& read) {
    const json j = checked(message, kind, from);
    try {
        return read(base::JsonField(j, "the " + std::string(kind) + " message of " + from));
    } catch (const base::JsonFileError& e) {
        throw MpiMessageError(e.what());
    } catch (const ControllerFileError& e) {
        throw MpiMessageError(e.what());
    } catch (const MissionFileError& e) {
        throw MpiMessageError(e.what());
    }
}

int threadsOf(const std::string& message, std::string_view kind, const std::string& from) {
    return readBody(message, kind, from,
                    [](const base::JsonField& f) { return f["threads"].integerIn(0, 1 << 20); });
}
} // namespace

std::string MpiMessage::hello(int threads) {
    return text("hello", {{"threads", threads}});
}

std::string MpiMessage::ready(int threads) {
    return text("ready", {{"threads", threads}});
}

std::string MpiMessage::mission(int id, const Mission& mission) {
    json body = {{"id", id}, {"mission", MissionFile::toJson(mission, MissionFile::LeadInMachine::Apart)}};
    if (mission.leadIn) {
        ControllerDescription machine;
        machine.first = mission.leadIn->machine;
        body["leadInMachine"] = machine.json();
    }
    return text("mission", std::move(body));
}

std::string MpiMessage::job(const SimulationJob& j) {
    return json{{"mission", j.mission}, {"seed", j.seed}, {"controller", j.controller.json()}}.dump();
}

std::string MpiMessage::jobs(const std::vector<std::pair<std::size_t, const std::string*>>& numbered) {
    // The header as text() writes it, with an empty list that the jobs are spliced into: each job's
    // object gets its number as its first member.
    std::string header = text("jobs", {{"jobs", json::array()}});
    const std::string empty = "\"jobs\":[]";
    const std::size_t at = header.find(empty);
    std::string out = header.substr(0, at + empty.size() - 1);
    for (std::size_t k = 0; k < numbered.size(); ++k) {
        const auto& [number, body] = numbered[k];
        out += k == 0 ? "{\"index\":" : ",{\"index\":";
        out += std::to_string(number);
        out += body->size() > 2 ? "," : "";
        out.append(*body, 1);
    }
    out.append(header, at + empty.size() - 1);
    return out;
}

std::string MpiMessage::jobs(const std::vector<SimulationJob>& batch, std::size_t first, std::size_t count) {
    std::vector<std::string> bodies;
    for (std::size_t i = first; i < first + count && i < batch.size(); ++i) {
        bodies.push_back(job(batch[i]));
    }
    std::vector<std::pair<std::size_t, const std::string*>> numbered;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        numbered.emplace_back(first + k, &bodies[k]);
    }
    return jobs(numbered);
}

int MpiMessage::helloThreads(const std::string& text, const std::string& from) {
    return threadsOf(text, "hello", from);
}

int MpiMessage::readyThreads(const std::string& text, const std::string& from) {
    return threadsOf(text, "ready", from);
}

std::pair<int, Mission> MpiMessage::missionOf(const std::string& text, const std::string& from) {
    return readBody(text, "mission", from, [](const base::JsonField& f) {
        const int id = f["id"].integerIn(0, std::numeric_limits<int>::max());
        if (!f.has("leadInMachine")) {
            return std::pair{id, MissionFile::fromJson(f["mission"].raw(), f.source())};
        }
        const ControllerDescription machine =
            ControllerDescription::fromJson(f["leadInMachine"].raw(), f.source());
        if (machine.switched()) {
            f["leadInMachine"].fail("a lead-in runs one state machine, not a switched pair");
        }
        return std::pair{id, MissionFile::fromJson(f["mission"].raw(), f.source(), &machine.first)};
    });
}

std::vector<std::pair<std::size_t, SimulationJob>> MpiMessage::jobsOf(const std::string& text,
                                                                      const std::string& from) {
    return readBody(text, "jobs", from, [](const base::JsonField& f) {
        std::vector<std::pair<std::size_t, SimulationJob>> out;
        const base::JsonField jobs = f["jobs"];
        for (std::size_t n = 0; n < jobs.size(); ++n) {
            const base::JsonField job = jobs[n];
            SimulationJob j;
            j.mission = job["mission"].integerIn(0, std::numeric_limits<int>::max());
            j.seed = job["seed"].unsignedInteger();
            j.controller = ControllerDescription::fromJson(job["controller"].raw(), f.source());
            out.emplace_back(
                static_cast<std::size_t>(job["index"].integer(0, std::numeric_limits<long long>::max())),
                std::move(j));
        }
        return out;
    });
}

std::vector<double> MpiMessage::results(const std::vector<std::size_t>& indices,
                                        const std::vector<RunFeatures>& features, double overheadSeconds,
                                        double simulatingSeconds) {
    std::vector<double> out;
    for (std::size_t n = 0; n < indices.size(); ++n) {
        out.push_back(static_cast<double>(indices[n]));
        out.push_back(static_cast<double>(features[n].size()));
        for (const std::vector<double>& phi : features[n]) {
            out.push_back(static_cast<double>(phi.size()));
            out.insert(out.end(), phi.begin(), phi.end());
        }
    }
    out.push_back(overheadSeconds);
    out.push_back(simulatingSeconds);
    return out;
}

MpiMessage::Results MpiMessage::resultsOf(const std::vector<double>& v, const std::string& from) {
    const auto bad = [&from]() {
        return MpiMessageError(from + " sent results that do not add up: it runs another build of dtf? (" +
                               std::string(kSameBuild) + ")");
    };
    if (v.size() < 2) {
        throw bad();
    }
    Results r;
    r.overheadSeconds = v[v.size() - 2];
    r.simulatingSeconds = v.back();
    const std::size_t end = v.size() - 2;
    // Each number is checked before use, so that a malformed message cannot read past its end; a count
    // cannot exceed what is left.
    const auto number = [&](std::size_t& p, double most) {
        if (p >= end || !(v[p] >= 0.0 && v[p] <= most) ||
            v[p] != static_cast<double>(static_cast<std::size_t>(v[p]))) {
            throw bad();
        }
        return static_cast<std::size_t>(v[p++]);
    };
    const auto count = [&](std::size_t& p) { return number(p, static_cast<double>(end)); };
    for (std::size_t p = 0; p < end;) {
        const std::size_t index = number(p, 9007199254740992.0); // 2^53: every index a double holds exactly
        RunFeatures f(count(p));
        for (std::vector<double>& phi : f) {
            const std::size_t len = count(p);
            if (len > end - p) {
                throw bad();
            }
            phi.assign(v.begin() + static_cast<std::ptrdiff_t>(p),
                       v.begin() + static_cast<std::ptrdiff_t>(p + len));
            p += len;
        }
        r.runs.emplace_back(index, std::move(f));
    }
    return r;
}

} // namespace dtf::core

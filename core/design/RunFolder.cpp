// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/RunFolder.h"

#include "base/AtomicFile.h"
#include "base/JsonFile.h"
#include "base/ReadFile.h"
#include "core/Version.h"
#include "core/control/FsmString.h"
#include "core/mission/MissionFile.h"
#include "core/mission/MissionIdentity.h"
#include "sim/SimulatorModel.h"

#include <algorithm>
#include <filesystem>

namespace dtf::core {

namespace fs = std::filesystem;

namespace {
// The files of a run folder (docs/run-folder.md).
constexpr std::string_view kSettings = "settings.json";
constexpr std::string_view kMission = "mission.json";
constexpr std::string_view kIterations = "iterations.jsonl";
constexpr std::string_view kRaces = "races";
constexpr std::string_view kController = "controller.json";
constexpr std::string_view kResult = "result.json";
constexpr std::string_view kTiming = "timing.json";
constexpr std::string_view kCost = "cost.json";
constexpr std::string_view kFailure = "failure.json";
/// What an archive keeps of a finished run: everything but the race logs.
constexpr std::string_view kKept[] = {kSettings, kMission, kIterations, kController, kTiming, kCost};

nlohmann::json readJson(const std::string& path) {
    try {
        return base::loadJson(path);
    } catch (const base::JsonFileError& e) {
        throw RunFolderError(e.what());
    }
}

void writeText(const std::string& path, const std::string& text, bool durable = true) {
    try {
        base::AtomicFile::writeAll(path, text, durable);
    } catch (const std::runtime_error& e) {
        throw RunFolderError(e.what());
    }
}
} // namespace

std::string_view stateKey(RunState s) {
    switch (s) {
    case RunState::Empty:
        return "empty";
    case RunState::Running:
        return "running";
    case RunState::InUse:
        return "busy";
    case RunState::Failed:
        return "failed";
    case RunState::Stopped:
        return "stopped";
    case RunState::Finished:
        return "finished";
    }
    return "empty";
}

RunFolder::RunFolder(std::string path) : path_(std::move(path)) {
}

std::string RunFolder::file(std::string_view name) const {
    return (fs::path(path_) / name).string();
}

RunFolder RunFolder::create(const std::string& path, const DesignSettings& settings, const Mission& mission) {
    RunFolder f(path);
    std::error_code ec;
    if (fs::exists(f.file(kSettings))) {
        throw RunFolderError(path + " holds another run (its settings.json): continue it with --resume " +
                             path + ", or choose another --out");
    }
    if (fs::exists(path) && !(fs::is_directory(path) && fs::is_empty(path, ec))) {
        throw RunFolderError(path + " exists and is not an empty folder: choose another --out");
    }
    if (!settings.missionPath.empty() && fs::exists(settings.missionPath)) {
        std::string theirs;
        try {
            theirs = missionIdentity(MissionFile::load(settings.missionPath));
        } catch (const MissionFileError&) {
            // an unreadable file differs from any mission
        }
        if (theirs != missionIdentity(mission)) {
            throw DesignSettingsError("the mission to design for is not the content of " +
                                      settings.missionPath +
                                      " (unsaved edits?): save it first, or run it without naming that file");
        }
    }
    fs::create_directories(fs::path(path) / kRaces, ec);
    if (ec) {
        throw RunFolderError(path + ": cannot create the run folder (" + ec.message() + ")");
    }
    try {
        MissionFile::save(mission, f.file(kMission));
    } catch (const std::runtime_error& e) {
        throw RunFolderError(path + ": " + e.what());
    }
    nlohmann::json j = settings.json();
    j["program"] = std::string(programVersion());
    j["commit"] = std::string(programCommit());
    j["simulator_model"] = sim::kSimulatorModel;
    // Written last: a folder with settings is a run that can be resumed.
    writeText(f.file(kSettings), j.dump(2) + "\n");
    return f;
}

bool RunFolder::holdsRun(const std::string& path) {
    return fs::exists(fs::path(path) / kSettings);
}

std::vector<RunFolder> RunFolder::under(const std::string& root) {
    std::vector<fs::path> paths;
    std::error_code ec;
    if (holdsRun(root)) {
        paths.emplace_back(root);
    }
    for (fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && it->path().filename() == kSettings &&
            it->path().parent_path() != fs::path(root)) {
            paths.push_back(it->path().parent_path());
        }
    }
    // By path, part by part ("2so" before "2so-seq"), as tables have always listed designs.
    std::sort(paths.begin(), paths.end());
    std::vector<RunFolder> out;
    for (const fs::path& p : paths) {
        out.emplace_back(p.string());
    }
    return out;
}

bool RunFolder::finished() const {
    return fs::exists(file(kResult));
}

std::string RunFolder::holder() const {
    return base::FolderLock::holder(path_);
}

RunState RunFolder::state() const {
    if (!holdsRun()) {
        return RunState::Empty;
    }
    if (finished()) {
        return RunState::Finished;
    }
    if (base::FolderLock::heldByThisProcess(path_)) {
        return RunState::Running;
    }
    if (!holder().empty()) {
        return RunState::InUse;
    }
    return failure().empty() ? RunState::Stopped : RunState::Failed;
}

std::string RunFolder::failure() const {
    if (!fs::exists(file(kFailure)) || finished()) {
        return {};
    }
    try {
        const nlohmann::json j = base::loadJson(file(kFailure));
        return j.is_object() ? j.value("reason", std::string("unknown reason")) : "unknown reason";
    } catch (const base::JsonFileError& e) {
        return e.what();
    }
}

DesignSettings RunFolder::settings() const {
    if (!holdsRun()) {
        throw RunFolderError(path_ + " holds no design run (no settings.json)");
    }
    const std::string p = file(kSettings);
    return DesignSettings::fromJson(readJson(p), p);
}

std::string RunFolder::program() const {
    const nlohmann::json j = readJson(file(kSettings));
    std::string s = j.is_object() ? j.value("program", std::string()) : std::string();
    if (const std::string c = j.is_object() ? j.value("commit", std::string()) : std::string(); !c.empty()) {
        s += (s.empty() ? "commit " : ", commit ") + c;
    }
    return s;
}

int RunFolder::simulatorModel() const {
    const std::string p = file(kSettings);
    const nlohmann::json j = readJson(p);
    if (!j.is_object() || !j.contains("simulator_model")) {
        return 1; // written before folders recorded it, when there was only the first model
    }
    const nlohmann::json& m = j.at("simulator_model");
    if (!m.is_number_integer() || m.get<int>() < 1) {
        throw RunFolderError(p + ": /simulator_model: must be a whole number of at least 1");
    }
    return m.get<int>();
}

void RunFolder::checkSimulatorModel() const {
    const int model = simulatorModel();
    if (model != sim::kSimulatorModel) {
        const std::string made = program();
        throw RunFolderError(path_ + " was begun on simulator model " + std::to_string(model) +
                             " and this program simulates model " + std::to_string(sim::kSimulatorModel) +
                             ": going on would mix two models in one design. Begin it again in a new folder, "
                             "or go on with a program of model " +
                             std::to_string(model) +
                             (made.empty() ? std::string() : " (it was begun by " + made + ")"));
    }
}

Mission RunFolder::mission() const {
    try {
        return MissionFile::load(file(kMission));
    } catch (const MissionFileError& e) {
        throw RunFolderError(e.what());
    }
}

std::string RunFolder::missionFile() const {
    return file(kMission);
}

std::string RunFolder::controllerFile() const {
    return file(kController);
}

bool RunFolder::holdsMission() const {
    return fs::exists(file(kMission));
}

DesignResult RunFolder::result() const {
    if (!finished()) {
        throw RunFolderError(path_ + " holds no finished design (no result.json)");
    }
    const std::string p = file(kResult);
    return DesignResult::fromJson(readJson(p), p);
}

std::vector<IterationRecord> RunFolder::iterations() const {
    std::vector<IterationRecord> out;
    const std::string p = file(kIterations);
    const std::optional<std::string> text = base::readFile(p);
    if (!text) {
        return out; // none yet
    }
    std::size_t start = 0;
    for (int line = 1; start < text->size(); ++line) {
        std::size_t end = text->find('\n', start);
        if (end == std::string::npos) {
            end = text->size();
        }
        const std::string row = text->substr(start, end - start);
        start = end + 1;
        if (row.empty()) {
            continue;
        }
        const std::string where = p + ":" + std::to_string(line);
        try {
            const nlohmann::json j = base::parseJson(row, where);
            out.push_back(IterationRecord::fromJson(base::JsonField(j, where)));
        } catch (const base::JsonFileError& e) {
            throw RunFolderError(e.what());
        }
    }
    return out;
}

std::optional<DesignCost> RunFolder::cost() const {
    const std::string p = file(kCost);
    if (!fs::exists(p)) {
        return std::nullopt;
    }
    return DesignCost::fromJson(readJson(p), p);
}

std::optional<DesignTiming> RunFolder::timing() const {
    const std::string p = file(kTiming);
    if (!fs::exists(p)) {
        return std::nullopt;
    }
    return DesignTiming::fromJson(readJson(p), p);
}

std::unique_ptr<base::FolderLock> RunFolder::lock() const {
    try {
        return std::make_unique<base::FolderLock>(path_);
    } catch (const base::FolderLockError& e) {
        throw RunFolderError(e.what());
    }
}

std::string RunFolder::raceLog(int loop, int iteration) const {
    return (fs::path(path_) / kRaces /
            ("loop-" + std::to_string(loop) + "-iteration-" + std::to_string(iteration) + ".jsonl"))
        .string();
}

std::string RunFolder::iterationLine(int loop, const LearningIteration& it) {
    return nlohmann::json{{"loop", loop},          {"iteration", it.iteration},
                          {"weights", it.weights}, {"margins", it.margins},
                          {"mu", it.mu},           {"distances", it.distances},
                          {"l2", it.l2},           {"controller", formatFsmString(it.machine)}}
        .dump();
}

void RunFolder::writeIterations(const std::vector<std::string>& lines) const {
    std::string text;
    for (const std::string& l : lines) {
        text += l + "\n";
    }
    writeText(file(kIterations), text);
}

void RunFolder::writeTiming(const DesignTiming& t, bool durable) const {
    writeText(file(kTiming), t.json().dump(2) + "\n", durable);
}

void RunFolder::writeFinish(const DesignResult& result, const DesignCost& cost) const {
    try {
        result.controller.save(file(kController));
    } catch (const std::runtime_error& e) {
        throw RunFolderError(e.what());
    }
    writeText(file(kCost), cost.json().dump(2) + "\n");
    writeText(file(kResult), result.json().dump(2) + "\n");
}

void RunFolder::writeFailure(const std::string& reason) const {
    writeText(file(kFailure), nlohmann::json{{"reason", reason}}.dump(2) + "\n");
}

void RunFolder::clearFailure() const {
    std::error_code ec;
    fs::remove(file(kFailure), ec);
}

void RunFolder::copyFinishedTo(const std::string& destination, const std::string& missionFile,
                               const std::optional<PathChange>& paths) const {
    DesignResult r = result(); // refuses an unfinished or broken run before anything is written
    const auto changed = [&paths](std::string text) {
        if (!paths || paths->from.empty()) {
            return text;
        }
        for (std::size_t at = text.find(paths->from); at != std::string::npos;
             at = text.find(paths->from, at + paths->to.size())) {
            text.replace(at, paths->from.size(), paths->to);
        }
        return text;
    };
    const bool hasMission = fs::exists(file(kMission));
    if (!hasMission && missionFile.empty()) {
        throw RunFolderError(path_ + " holds no mission.json");
    }
    if (!hasMission) {
        try {
            MissionFile::load(missionFile); // a mission, before it is copied in
        } catch (const MissionFileError& e) {
            throw RunFolderError(e.what());
        }
    }
    std::error_code ec;
    if (fs::exists(destination) && !(fs::is_directory(destination) && fs::is_empty(destination, ec))) {
        throw RunFolderError(destination + " exists and is not an empty folder");
    }
    fs::create_directories(destination, ec);
    if (ec) {
        throw RunFolderError(destination + ": cannot create the folder (" + ec.message() + ")");
    }
    const RunFolder to(destination);
    for (const std::string_view name : kKept) {
        const std::optional<std::string> text = base::readFile(file(name));
        if (text) {
            writeText(to.file(name), *text);
        }
    }
    if (paths) {
        nlohmann::json j = readJson(file(kSettings));
        for (const char* key : {"mission", "baselineFolder"}) {
            if (j.contains(key) && j[key].is_string()) {
                j[key] = changed(j[key].get<std::string>());
            }
        }
        writeText(to.file(kSettings), j.dump(2) + "\n");
        r.controller.note = changed(r.controller.note);
        try {
            r.controller.save(to.file(kController));
        } catch (const std::runtime_error& e) {
            throw RunFolderError(e.what());
        }
    }
    if (!hasMission) {
        const std::optional<std::string> text = base::readFile(missionFile);
        if (!text) {
            throw RunFolderError(missionFile + ": cannot be read");
        }
        writeText(to.file(kMission), *text);
    }
    // The result in the current version (a version-1 file gains its score's seeds); written last, as a
    // design writes it.
    writeText(to.file(kResult), r.json().dump(2) + "\n");
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The mission file format: the shipped missions, round trips, malformed files, killed writers.
#include "base/AtomicFile.h"
#include "core/mission/MissionFile.h"
#include "sim/robot/Epuck.h"
#include "tests/ShippedMissions.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace dtf;
using nlohmann::json;

using dtf::test::shipped;

namespace {

json readJson(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}
} // namespace

class TestMissionFile : public QObject {
    Q_OBJECT

private slots:
    void shippedMissionsLoad();
    void compositeIsItsTwoSubMissions();
    void roundTrip();
    void existingFilesWriteBackByteForByte();
    void unknownFieldsIgnored();
    void regionAndFixedStarts();
    void malformed_data();
    void malformed();
    void killedWriterKeepsPreviousFile();
};

void TestMissionFile::shippedMissionsLoad() {
    const QStringList names = {"A",  "B",  "C",  "D",  "E",  "AB", "BA", "CB", "BC",
                               "CD", "DC", "EA", "AE", "BE", "EB", "DE", "ED"};
    for (const QString& n : names) {
        const core::Mission m = core::MissionFile::load(shipped(n.toStdString()));
        QCOMPARE(QString::fromStdString(m.name), n);
        QCOMPARE(m.subMissions.size(), static_cast<std::size_t>(n.size()));
        QCOMPARE(m.duration, 60.0 * n.size());
        QCOMPARE(m.floor.size(), std::size_t{3});
        for (std::size_t s = 0; s < m.subMissions.size(); ++s) {
            QCOMPARE(m.subMissions[s].label, std::string(1, n[static_cast<int>(s)].toLatin1()));
            QCOMPARE(m.subMissions[s].end, 60.0 * static_cast<double>(s + 1));
            QCOMPARE(m.subMissions[s].demonstrations.size(), std::size_t{5});
            QVERIFY(!m.subMissions[s].description.empty());
        }
        QVERIFY(m.source.find("Demo-Fruit") != std::string::npos);
    }
    // A's demonstrations are the public ones, first robot of the first demonstration as published.
    const core::Mission a = core::MissionFile::load(shipped("A"));
    QCOMPARE(a.subMissions[0].demonstrations[0].robots[0].x, -0.2697747);
    QCOMPARE(a.subMissions[0].demonstrations[0].robots[0].y, -0.05395651);
}

void TestMissionFile::compositeIsItsTwoSubMissions() {
    const core::Mission ab = core::MissionFile::load(shipped("AB"));
    const core::Mission a = core::MissionFile::load(shipped("A"));
    const core::Mission b = core::MissionFile::load(shipped("B"));
    QCOMPARE(ab.subMissions[0].demonstrations[3].robots[7].x, a.subMissions[0].demonstrations[3].robots[7].x);
    QCOMPARE(ab.subMissions[1].demonstrations[2].robots[5].y, b.subMissions[0].demonstrations[2].robots[5].y);
    // The walls turn blue at 60 s in the composite mission only, the corner staying green.
    const sim::Arena arena = ab.arena();
    std::vector<sim::Colour> c(arena.blocks().size());
    arena.schedule().coloursAt(59.9, c.data(), static_cast<int>(c.size()));
    QCOMPARE(c[5], sim::Colour::Red);
    QCOMPARE(c[0], sim::Colour::Green);
    arena.schedule().coloursAt(60.0, c.data(), static_cast<int>(c.size()));
    QCOMPARE(c[5], sim::Colour::Blue);
    QCOMPARE(c[23], sim::Colour::Green);
    a.arena().schedule().coloursAt(60.0, c.data(), static_cast<int>(c.size()));
    QCOMPARE(c[5], sim::Colour::Red);
}

void TestMissionFile::roundTrip() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("m.json").toStdString();
    const core::Mission m = core::MissionFile::load(shipped("CD"));
    core::MissionFile::save(m, path);
    const core::Mission back = core::MissionFile::load(path);
    QCOMPARE(core::MissionFile::toJson(back).dump(), core::MissionFile::toJson(m).dump());
    QCOMPARE(back.subMissions[1].demonstrations[4].robots[19].x,
             m.subMissions[1].demonstrations[4].robots[19].x);
}

void TestMissionFile::existingFilesWriteBackByteForByte() {
    // What groups committed results is a hash of the writer's output: every file written before the
    // arena editor (the bundled missions, the committed designs' own missions) must come out of the writer
    // as it is on disk, but for the generator line (the program's version).
    QStringList files;
    for (const QString& f : QDir(DTF_MISSIONS_DIR).entryList({"*.json"}, QDir::Files, QDir::Name)) {
        files << QStringLiteral(DTF_MISSIONS_DIR "/") + f;
    }
    const QString runs = QStringLiteral(DTF_BENCH_RESULTS_DIR "/twelve-missions/runs");
    for (const QString& mission : QDir(runs).entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
        for (const QString& method :
             QDir(runs + '/' + mission).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
            files << runs + '/' + mission + '/' + method + QStringLiteral("/design-1/mission.json");
        }
    }
    QVERIFY(files.size() >= 20 + 12 * 4);
    const auto withoutGenerator = [](std::string text) {
        const std::size_t at = text.find("\n \"generator\": ");
        if (at != std::string::npos) {
            text.erase(at, text.find('\n', at + 1) - at);
        }
        return text;
    };
    for (const QString& f : files) {
        std::ifstream in(f.toStdString(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string written =
            core::MissionFile::toJson(core::MissionFile::load(f.toStdString())).dump(1) + "\n";
        QVERIFY2(withoutGenerator(written) == withoutGenerator(text), qPrintable(f));
        QVERIFY(core::MissionFile::toJson(core::MissionFile::load(f.toStdString()))["version"] == "1.0");
    }
}

void TestMissionFile::unknownFieldsIgnored() {
    QTemporaryDir dir;
    json j = readJson(shipped("A"));
    j["futureField"] = {{"anything", 1}};
    j["version"] = "1.7"; // a newer minor version is read
    j["subMissions"][0]["colourOfTheDay"] = "teal";
    const std::string path = dir.filePath("m.json").toStdString();
    writeText(path, j.dump());
    QCOMPARE(core::MissionFile::load(path).subMissions.size(), std::size_t{1});
}

void TestMissionFile::regionAndFixedStarts() {
    QTemporaryDir dir;
    json j = readJson(shipped("A"));
    j["start"] = {{"kind", "region"},
                  {"region", {{"kind", "disc"}, {"centre", {0.0, 0.0}}, {"radius", 0.3}}}};
    const std::string path = dir.filePath("m.json").toStdString();
    writeText(path, j.dump());
    const core::Mission m = core::MissionFile::load(path);
    QVERIFY(m.start.region().has_value());
    dtf::base::RandomGenerator rng(3);
    for (const sim::Pose& p : m.start.draw(m.arena(), 20, sim::epuck::kBodyRadius, rng)) {
        QVERIFY(p.position.length() <= 0.3);
    }
    json poses = json::array();
    for (int i = 0; i < 20; ++i) {
        poses.push_back({-0.5 + 0.05 * i * 1.5, 0.0, 0.1 * i});
    }
    j["start"] = {{"kind", "fixed"}, {"poses", poses}};
    writeText(path, j.dump());
    const core::Mission f = core::MissionFile::load(path);
    QVERIFY(f.start.isFixed());
    QCOMPARE(f.start.poses()[3].heading, 0.3);
    core::MissionFile::save(f, path); // and back
    QCOMPARE(core::MissionFile::load(path).start.poses()[19].position.x, f.start.poses()[19].position.x);
}

void TestMissionFile::malformed_data() {
    QTest::addColumn<QString>("content");
    QTest::addColumn<QString>("where"); // the JSON path, or for text that is not JSON a word of the message
    QTest::addColumn<QString>("problem");
    const json base = readJson(shipped("AB"));
    const auto edit = [&](const std::function<void(json&)>& f) {
        json j = base;
        f(j);
        return QString::fromStdString(j.dump());
    };
    const std::string robot = "/subMissions/0/demonstrations/2/robots";
    QTest::newRow("not JSON") << "{\"format\": \"dtf-mission\","
                              << "JSON"
                              << "line";
    QTest::newRow("not an object") << "[1, 2]"
                                   << "/"
                                   << "JSON object";
    QTest::newRow("wrong format string") << edit([](json& j) { j["format"] = "dtf-mision"; }) << "/format"
                                         << "dtf-mission";
    QTest::newRow("newer major version") << edit([](json& j) { j["version"] = "2.0"; }) << "/version"
                                         << "newer than this program";
    QTest::newRow("version not a string") << edit([](json& j) { j["version"] = 1; }) << "/version"
                                          << "string";
    QTest::newRow("19 robots") << edit([&](json& j) {
        j["subMissions"][0]["demonstrations"][2]["robots"].erase(5);
    }) << QString::fromStdString(robot)
                               << "has 19 robots";
    QTest::newRow("robot outside the arena") << edit([&](json& j) {
        j["subMissions"][0]["demonstrations"][2]["robots"][7] = {0.95, 0.5};
    }) << QString::fromStdString(robot + "/7")
                                             << "outside the arena";
    QTest::newRow("two robots on one spot") << edit([&](json& j) {
        auto& r = j["subMissions"][0]["demonstrations"][2]["robots"];
        r[9] = r[4];
    }) << QString::fromStdString(robot + "/9")
                                            << "robot 10 lies on top of robot 5";
    QTest::newRow("NaN coordinate") << edit([&](json& j) {
        j["subMissions"][0]["demonstrations"][2]["robots"][3][0] = "NaN";
    }) << QString::fromStdString(robot + "/3/0")
                                    << "must be a number";
    QTest::newRow("infinite coordinate")
        << QString::fromStdString(base.dump()).replace("-0.2697747", "1e999") << "not valid JSON"
        << "number overflow";
    QTest::newRow("a robot as a single number")
        << edit([&](json& j) { j["subMissions"][0]["demonstrations"][2]["robots"][3] = 0.5; })
        << QString::fromStdString(robot + "/3") << "array";
    QTest::newRow("no sub-missions") << edit([](json& j) { j["subMissions"] = json::array(); })
                                     << "/subMissions"
                                     << "at least one sub-mission";
    QTest::newRow("end times out of order")
        << edit([](json& j) { j["subMissions"][1]["end"] = 50; }) << "/subMissions/1/end"
        << "later than the previous";
    QTest::newRow("end after the mission")
        << edit([](json& j) { j["subMissions"][1]["end"] = 130; }) << "/subMissions/1/end"
        << "after the end of the mission";
    QTest::newRow("end between steps")
        << edit([](json& j) { j["subMissions"][0]["end"] = 60.05; }) << "/subMissions/0/end"
        << "control steps";
    QTest::newRow("duplicate label") << edit([](json& j) { j["subMissions"][1]["label"] = "A"; })
                                     << "/subMissions/1/label"
                                     << "earlier sub-mission";
    QTest::newRow("no demonstrations")
        << edit([](json& j) { j["subMissions"][1]["demonstrations"] = json::array(); })
        << "/subMissions/1/demonstrations"
        << "at least one demonstration";
    QTest::newRow("unknown patch kind")
        << edit([](json& j) { j["arena"]["floor"][1]["kind"] = "ellipse"; }) << "/arena/floor/1/kind"
        << "ellipse";
    QTest::newRow("polygon of two vertices")
        << edit([](json& j) { j["arena"]["floor"][2]["vertices"].erase(0); }) << "/arena/floor/2/vertices"
        << "at least 3";
    QTest::newRow("floor colour 2") << edit([](json& j) { j["arena"]["floor"][0]["colour"] = 2; })
                                    << "/arena/floor/0/colour"
                                    << "[0, 1]";
    QTest::newRow("unknown wall colour")
        << edit([](json& j) { j["arena"]["walls"][0]["colour"] = "purple"; }) << "/arena/walls/0/colour"
        << "purple";
    QTest::newRow("block 30") << edit([](json& j) { j["arena"]["walls"][1]["blocks"] = {30}; })
                              << "/arena/walls/1/blocks/0"
                              << "0..23";
    QTest::newRow("unknown arena") << edit([](json& j) { j["arena"]["kind"] = "square"; }) << "/arena/kind"
                                   << "square";
    QTest::newRow("no duration") << edit([](json& j) { j.erase("duration"); }) << "/duration"
                                 << "missing";
    QTest::newRow("fixed start of 19") << edit([](json& j) {
        j["start"] = {{"kind", "fixed"}, {"poses", json::array()}};
        for (int i = 0; i < 19; ++i) {
            j["start"]["poses"].push_back({0.1 * i - 0.9, 0.0, 0.0});
        }
    }) << "/start/poses"
                                       << "20 poses";
    QTest::newRow("unknown start") << edit([](json& j) {
        j["start"] = {{"kind", "anywhere"}};
    }) << "/start/kind"
                                   << "anywhere";
    // The lead-in's machine is read with the mission, not first when it runs.
    QTest::newRow("lead-in machine not an FSM") << edit([](json& j) {
        j["leadIn"] = {{"controller", "--nstates 1 --s0 0"}, {"duration", 60}};
    }) << "/leadIn/controller"
                                                << "--rwm0";
}

void TestMissionFile::malformed() {
    QFETCH(QString, content);
    QFETCH(QString, where);
    QFETCH(QString, problem);
    QTemporaryDir dir;
    const std::string path = dir.filePath("bad.json").toStdString();
    writeText(path, content.toStdString());
    try {
        core::MissionFile::load(path);
        QFAIL("accepted");
    } catch (const core::MissionFileError& e) {
        const QString m = QString::fromUtf8(e.what());
        QVERIFY2(m.startsWith(QString::fromStdString(path) + ": "), qPrintable(m));
        QVERIFY2(m.contains(where), qPrintable(m + "  (expected the path " + where + ")"));
        QVERIFY2(m.contains(problem), qPrintable(m + "  (expected " + problem + ")"));
        QVERIFY2(!m.contains('\n'), "one line");
    }
}

void TestMissionFile::killedWriterKeepsPreviousFile() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("m.json").toStdString();
    const core::Mission m = core::MissionFile::load(shipped("AB"));
    core::MissionFile::save(m, path);
    const std::string before = core::MissionFile::toJson(m).dump(1) + "\n";
    const pid_t child = fork();
    if (child == 0) {
        // Half of a new version, then killed before commit(): as a crash or kill -9 mid-save would.
        dtf::base::AtomicFile f(path);
        f.write(before.substr(0, before.size() / 2));
        std::raise(SIGKILL);
        _exit(0);
    }
    int status = 0;
    QCOMPARE(waitpid(child, &status, 0), child);
    QVERIFY(WIFSIGNALED(status));
    std::ifstream in(path, std::ios::binary);
    const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    QCOMPARE(after, before);
    QCOMPARE(core::MissionFile::load(path).subMissions.size(), std::size_t{2});
}

QTEST_GUILESS_MAIN(TestMissionFile)
#include "tst_missionfile.moc"

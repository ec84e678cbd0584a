// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The MPI wire's messages, without MPI: each kind reads back what was written (the machines, the lead-in's
// too, as dtf-controller JSON), and a message of another build or kind is refused with a message that says
// so. (tst_cli runs the wire under mpirun.)
#include "core/control/FsmString.h"
#include "core/mission/MissionFile.h"
#include "core/mpi/MpiMessage.h"
#include "tests/ShippedMissions.h"

#include <QTest>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>

using namespace dtf;

namespace {
core::Mission withLeadIn() {
    const core::Mission de = dtf::test::shortDE();
    core::Mission m = de.alone(1);
    const core::Mission before = de.alone(0);
    m.leadIn = core::LeadIn{core::parseFsmString("--nstates 1 --s0 0 --rwm0 50 --cle0 4"), before.walls,
                            before.start, before.duration};
    return m;
}

/// The message `text` with its header field `key` set to `value`.
std::string withHeader(const std::string& text, const std::string& key, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(text);
    j[key] = value;
    return j.dump();
}

/// What reading `text` as a hello throws ("" when it does not).
QString helloRefusal(const std::string& text) {
    try {
        core::MpiMessage::helloThreads(text, "rank 0");
        return {};
    } catch (const core::MpiMessageError& e) {
        return QString::fromStdString(e.what());
    }
}
} // namespace

class TestMpiMessage : public QObject {
    Q_OBJECT

private slots:
    void greetingReadsBack();
    void missionReadsBackWithItsLeadInMachineApart();
    void jobsReadBack();
    void resultsReadBack();
    void otherBuildIsRefused();
    void otherKindIsRefused();
    void malformedResultsAreRefused();
};

void TestMpiMessage::greetingReadsBack() {
    QCOMPARE(core::MpiMessage::helloThreads(core::MpiMessage::hello(3), "rank 0"), 3);
    QCOMPARE(core::MpiMessage::readyThreads(core::MpiMessage::ready(0), "MPI rank 1"), 0);
    const nlohmann::json j = nlohmann::json::parse(core::MpiMessage::hello(3));
    QCOMPARE(j["format"].get<std::string>(), std::string("dtf-mpi"));
    QCOMPARE(j["version"].get<int>(), core::MpiMessage::kVersion);
    QCOMPARE(j["kind"].get<std::string>(), std::string("hello"));
}

void TestMpiMessage::missionReadsBackWithItsLeadInMachineApart() {
    for (const core::Mission& m : {dtf::test::shortDE(), withLeadIn()}) {
        const std::string text = core::MpiMessage::mission(4, m);
        const auto [id, back] = core::MpiMessage::missionOf(text, "rank 0");
        QCOMPARE(id, 4);
        // As the mission file would hold it, lead-in machine included.
        QCOMPARE(core::MissionFile::toJson(back).dump(), core::MissionFile::toJson(m).dump());
        const nlohmann::json j = nlohmann::json::parse(text);
        QCOMPARE(j.contains("leadInMachine"), m.leadIn.has_value());
        if (m.leadIn) {
            QVERIFY(back.leadIn->machine == m.leadIn->machine);
            // The machine travels once, as dtf-controller JSON, not as the mission file's FSM string.
            QVERIFY(!j["mission"]["leadIn"].contains("controller"));
            QCOMPARE(j["leadInMachine"]["format"].get<std::string>(), std::string("dtf-controller"));
            QCOMPARE(j["leadInMachine"]["fsm"].get<std::string>(), core::formatFsmString(m.leadIn->machine));
        }
    }
    // A lead-in machine that is a switched pair is refused, naming the field.
    nlohmann::json j = nlohmann::json::parse(core::MpiMessage::mission(0, withLeadIn()));
    j["leadInMachine"]["kind"] = "switched";
    j["leadInMachine"]["first"] = j["leadInMachine"]["fsm"];
    j["leadInMachine"]["second"] = j["leadInMachine"]["fsm"];
    try {
        core::MpiMessage::missionOf(j.dump(), "rank 0");
        QFAIL("a switched lead-in machine was taken");
    } catch (const core::MpiMessageError& e) {
        QVERIFY2(
            QString(e.what()).contains(QStringLiteral("/leadInMachine: a lead-in runs one state machine")),
            e.what());
    }
}

void TestMpiMessage::jobsReadBack() {
    core::ControllerDescription single;
    single.first = core::parseFsmString("--nstates 1 --s0 1");
    core::ControllerDescription both = single;
    both.second = core::parseFsmString("--nstates 1 --s0 0 --rwm0 50");
    both.modules = "chocolate";
    const std::vector<core::SimulationJob> batch = {{0, single, 1},
                                                    {2, both, std::numeric_limits<std::uint64_t>::max()},
                                                    {1, single, 12345678901234567890ULL}};
    const auto jobs = core::MpiMessage::jobsOf(core::MpiMessage::jobs(batch, 1, 5), "rank 0");
    QCOMPARE(jobs.size(), std::size_t{2}); // from 1, to the end of the batch
    for (std::size_t n = 0; n < jobs.size(); ++n) {
        const core::SimulationJob& want = batch[n + 1];
        QCOMPARE(jobs[n].first, n + 1);
        QCOMPARE(jobs[n].second.mission, want.mission);
        QCOMPARE(jobs[n].second.seed, want.seed);
        QCOMPARE(jobs[n].second.controller.json().dump(), want.controller.json().dump());
        QVERIFY(jobs[n].second.controller.first == want.controller.first);
    }
}

void TestMpiMessage::resultsReadBack() {
    const std::vector<core::RunFeatures> features = {{{0.1, 0.2}, {1.0 / 3.0}}, {{}}};
    const core::MpiMessage::Results r =
        core::MpiMessage::resultsOf(core::MpiMessage::results({7, 2}, features, 0.25, 1.5), "MPI rank 1");
    QCOMPARE(r.overheadSeconds, 0.25);
    QCOMPARE(r.simulatingSeconds, 1.5);
    QCOMPARE(r.runs.size(), std::size_t{2});
    QCOMPARE(r.runs[0].first, std::size_t{7});
    QVERIFY(r.runs[0].second == features[0]); // doubles as they are
    QCOMPARE(r.runs[1].first, std::size_t{2});
    QVERIFY(r.runs[1].second == features[1]);
}

void TestMpiMessage::otherBuildIsRefused() {
    const std::string hello = core::MpiMessage::hello(1);
    QVERIFY(helloRefusal(hello).isEmpty());
    // A newer and an older wire: refused both ways, naming the sender, both versions and what to do.
    for (const int version : {core::MpiMessage::kVersion + 1, core::MpiMessage::kVersion - 1}) {
        const QString e = helloRefusal(withHeader(withHeader(hello, "version", version), "dtf", "9.9.9"));
        QVERIFY2(e.startsWith(QStringLiteral("rank 0 runs another build of dtf: it speaks dtf-mpi version %1 "
                                             "(dtf 9.9.9), this rank version %2")
                                  .arg(version)
                                  .arg(core::MpiMessage::kVersion)),
                 qPrintable(e));
        QVERIFY2(e.endsWith(QStringLiteral("run the same build of dtf on every rank")), qPrintable(e));
    }
    // A build from before the wire had a header: its greeting was {"threads": N}, its answer an MPI_INT.
    QVERIFY2(helloRefusal(R"({"threads": 1})").contains(QStringLiteral("rank 0 sent no dtf-mpi message")),
             qPrintable(helloRefusal(R"({"threads": 1})")));
    const int threads = 2;
    QVERIFY(helloRefusal(std::string(reinterpret_cast<const char*>(&threads), sizeof threads))
                .contains(QStringLiteral("sent no dtf-mpi message")));
    QVERIFY(
        helloRefusal(withHeader(hello, "format", "dtf-controller")).contains(QStringLiteral("no dtf-mpi")));
    QVERIFY(helloRefusal(withHeader(hello, "version", "1")).contains(QStringLiteral("version \"1\"")));
}

void TestMpiMessage::otherKindIsRefused() {
    const QString kind = helloRefusal(core::MpiMessage::ready(1));
    QVERIFY2(kind == QStringLiteral("rank 0 sent a \"ready\" message where a \"hello\" message was due"),
             qPrintable(kind));
    try {
        core::MpiMessage::jobsOf(withHeader(core::MpiMessage::jobs({}, 0, 0), "jobs", 3), "rank 0");
        QFAIL("jobs that are not a list were taken");
    } catch (const core::MpiMessageError& e) {
        QVERIFY2(QString(e.what()).startsWith(QStringLiteral("the jobs message of rank 0: /jobs:")),
                 e.what());
    }
}

void TestMpiMessage::malformedResultsAreRefused() {
    std::vector<double> v = core::MpiMessage::results({0}, {{{1.0, 2.0}}}, 0.0, 0.0);
    v[2] = 50.0; // a length past the end
    QVERIFY_THROWS_EXCEPTION(core::MpiMessageError, core::MpiMessage::resultsOf(v, "MPI rank 1"));
    QVERIFY_THROWS_EXCEPTION(core::MpiMessageError, core::MpiMessage::resultsOf({}, "MPI rank 1"));
    QVERIFY_THROWS_EXCEPTION(core::MpiMessageError,
                             core::MpiMessage::resultsOf({-1.0, 0.0, 0.0}, "MPI rank 1"));
    QVERIFY_THROWS_EXCEPTION(core::MpiMessageError,
                             core::MpiMessage::resultsOf({0.5, 0.0, 0.0}, "MPI rank 1"));
}

QTEST_GUILESS_MAIN(TestMpiMessage)
#include "tst_mpimessage.moc"

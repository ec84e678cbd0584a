// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The `dtf simulate` command line, run as a real process: output, exit statuses, one-line errors, repeatable
// runs, JSON and recordings.

#include "core/control/FsmString.h"
#include "core/design/ManualBaseline.h"
#include "core/design/RunFolder.h"
#include "core/evaluation/MissionRun.h"
#include "core/evaluation/RecordedRun.h"
#include "core/evaluation/SimulationPool.h"
#include "core/features/FeatureMap.h"
#include "core/mission/MissionFile.h"
#include "core/mpi/MpiMessage.h"
#include "sim/Recording.h"
#include "tests/ShippedMissions.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <nlohmann/json.hpp>

#include <bit>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <memory>
#include <sys/types.h>
#include <vector>

#ifndef DTF_EXECUTABLE
#error "DTF_EXECUTABLE must name the dtf program"
#endif

namespace {

struct Run {
    int exitCode = -1;
    bool crashed = true;
    QString out;
    QString err;
};

Run runProgram(const QString& program, const QStringList& arguments, const QString& workingDirectory = {},
               int timeoutMs = 60000) {
    QProcess p;
    p.setProgram(program);
    p.setArguments(arguments);
    p.setWorkingDirectory(workingDirectory);
    p.start();
    Run r;
    if (!p.waitForStarted(10000) || !p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.crashed = p.exitStatus() != QProcess::NormalExit;
    r.exitCode = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

Run runDtf(const QStringList& arguments) {
    return runProgram(QStringLiteral(DTF_EXECUTABLE), arguments);
}

struct PoseLine {
    int robot;
    double x, y, heading;
};

/// The robot table of the text output.
std::vector<PoseLine> poseLines(const QString& out) {
    static const QRegularExpression line(
        QStringLiteral(R"(^\s+(\d+)\s+(-?\d+\.\d{6})\s+(-?\d+\.\d{6})\s+(-?\d+\.\d{6})$)"));
    std::vector<PoseLine> poses;
    for (const QString& l : out.split(QLatin1Char('\n'))) {
        const QRegularExpressionMatch m = line.match(l);
        if (m.hasMatch()) {
            poses.push_back({m.captured(1).toInt(), m.captured(2).toDouble(), m.captured(3).toDouble(),
                             m.captured(4).toDouble()});
        }
    }
    return poses;
}

QString describe(const Run& r) {
    return QStringLiteral("exit %1, stdout:\n%2\nstderr:\n%3").arg(r.exitCode).arg(r.out, r.err);
}

QString readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}
} // namespace

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void simulatePrintsPoses();
    void badInput_data();
    void badInput();
    void unwritableRecordingLeavesNothing();
    void sameSeedSameOutput();
    void otherSeedOtherOutput();
    void noNoiseFlag();
    void jsonOutput();
    void jsonCapturesAtSubMissionEnds();
    void recordingOfARun();
    void version();
    void simulateFsm();
    void simulateControllerFile();
    void fsmExplain();
    void fsmExplainRejects();
    void fsmRandomAndParameters();
    void evaluateBaseline();
    void evaluateJson();
    void evaluateRunGivesTheRecordedScore_data();
    void evaluateRunGivesTheRecordedScore();
    void evaluateBadInput_data();
    void evaluateBadInput();
    void missionCheck();
    void missionFeatures();
    void missionCompose();
    void reportJoinsFolders();
    void simulateMission();
    void leadInMissionRunsAsInThePoolAndTheReplay();
    void tuneScenario();
    void tuneKilledAndResumed();
    void tuneBadInput_data();
    void tuneBadInput();
    void tuneForbiddenInitialAndTesting();
    void tuneRefusesUnsupportedOptions();
    void tuneDropsForbiddenInitialConfigurations();
    void designBadInput_data();
    void designBadInput();
    void designRefusesAFolderHoldingAnotherRun();
    void designFolderInUseIsRefused();
    void designKilledInSecondIterationResumes();
    void warmStartIsWrittenAndKept();
    void experimentSmokeOnOneMission();
    void experimentKilledWithTwoDesignsInFlightResumes();
    void designsOfEachRacingMethodOnTheExampleMission();
    void figuresGroupByMissionNotName();
    // Declared whether or not MPI was found, so that a build without it reports them as skipped instead
    // of passing with fewer tests.
    void mpiDesignIsIdenticalToLocal_data();
    void mpiDesignIsIdenticalToLocal();
    void mpiWorkerKilledStopsTheRunAndItResumes();
    void mpiPoolRefusesWorkAfterAnError();
    void mpiRankOfAnotherBuildIsRefused();
    void mpiExperimentIsIdenticalToLocal();
};

void TestCli::simulatePrintsPoses() {
    const Run r = runDtf({QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("5"),
                          QStringLiteral("--duration"), QStringLiteral("2")});
    QVERIFY2(!r.crashed && r.exitCode == 0, qPrintable(describe(r)));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY(lines.size() >= 1);
    QVERIFY2(
        QRegularExpression(QStringLiteral(R"(^simulated 20 robots for 2\.0 s \(seed 5\) in \d+\.\d+ s$)"))
            .match(lines[0])
            .hasMatch(),
        qPrintable(lines[0]));
    const std::vector<PoseLine> poses = poseLines(r.out);
    QCOMPARE(poses.size(), std::size_t{20});
    for (std::size_t i = 0; i < poses.size(); ++i) {
        QCOMPARE(poses[i].robot, static_cast<int>(i));
        // Inside the hexagon, heading in [-pi, pi].
        QVERIFY(std::abs(poses[i].x) < 1.0 && std::abs(poses[i].y) < 0.8661);
        QVERIFY(std::abs(poses[i].heading) <= 3.141593);
    }
}

void TestCli::badInput_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("named");
    QTest::newRow("--seed abc") << QStringList{QStringLiteral("--seed"), QStringLiteral("abc")}
                                << QStringLiteral("--seed");
    QTest::newRow("--seed -5") << QStringList{QStringLiteral("--seed"), QStringLiteral("-5")}
                               << QStringLiteral("--seed");
    QTest::newRow("--duration 0.01") << QStringList{QStringLiteral("--duration"), QStringLiteral("0.01")}
                                     << QStringLiteral("duration");
    QTest::newRow("--robots -3") << QStringList{QStringLiteral("--robots"), QStringLiteral("-3")}
                                 << QStringLiteral("-3");
    QTest::newRow("--duration xyz") << QStringList{QStringLiteral("--duration"), QStringLiteral("xyz")}
                                    << QStringLiteral("duration");
    QTest::newRow("--duration -1") << QStringList{QStringLiteral("--duration"), QStringLiteral("-1")}
                                   << QStringLiteral("duration");
    QTest::newRow("--duration 0") << QStringList{QStringLiteral("--duration"), QStringLiteral("0")}
                                  << QStringLiteral("duration");
    QTest::newRow("--duration nan") << QStringList{QStringLiteral("--duration"), QStringLiteral("nan")}
                                    << QStringLiteral("duration");
    QTest::newRow("--robots 5000") << QStringList{QStringLiteral("--robots"), QStringLiteral("5000")}
                                   << QStringLiteral("5000");
    QTest::newRow("--robots abc") << QStringList{QStringLiteral("--robots"), QStringLiteral("abc")}
                                  << QStringLiteral("--robots");
    QTest::newRow("--record in a missing folder")
        << QStringList{QStringLiteral("--duration"), QStringLiteral("1"), QStringLiteral("--record"),
                       QStringLiteral("/nonexistent/dir/x.rec")}
        << QStringLiteral("/nonexistent/dir/x.rec");
    QTest::newRow("unknown option") << QStringList{QStringLiteral("--bogus")} << QStringLiteral("--bogus");
    QTest::newRow("--fsm with an unknown behaviour")
        << QStringList{QStringLiteral("--fsm"), QStringLiteral("--nstates 1 --s0 7")}
        << QStringLiteral("--s0 7");
    QTest::newRow("--fsm with 5 states")
        << QStringList{QStringLiteral("--fsm"), QStringLiteral("--nstates 5 --s0 1")}
        << QStringLiteral("--nstates 5");
    QTest::newRow("--controller missing")
        << QStringList{QStringLiteral("--controller"), QStringLiteral("/nonexistent/c.json")}
        << QStringLiteral("/nonexistent/c.json");
    QTest::newRow("--fsm and --controller")
        << QStringList{QStringLiteral("--fsm"), QStringLiteral("--nstates 1 --s0 1"),
                       QStringLiteral("--controller"), QStringLiteral("c.json")}
        << QStringLiteral("--controller");
}

void TestCli::badInput() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, named);
    const Run r = runDtf(QStringList{QStringLiteral("simulate")} + arguments);
    QVERIFY2(!r.crashed, qPrintable(describe(r)));
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.out.isEmpty(), qPrintable(describe(r)));
    // Exactly one line on stderr, naming the problem.
    QVERIFY2(r.err.endsWith(QLatin1Char('\n')) && r.err.count(QLatin1Char('\n')) == 1,
             qPrintable(describe(r)));
    QVERIFY2(r.err.contains(named), qPrintable(r.err));
    QVERIFY(!QFile::exists(QStringLiteral("/nonexistent/dir/x.rec")));
}

void TestCli::unwritableRecordingLeavesNothing() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("missing/x.rec"));
    const Run r = runDtf({QStringLiteral("simulate"), QStringLiteral("--duration"), QStringLiteral("1"),
                          QStringLiteral("--record"), path});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(path) && r.err.count(QLatin1Char('\n')) == 1, qPrintable(r.err));
    QVERIFY(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
}

void TestCli::sameSeedSameOutput() {
    const QStringList args = {QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("5"),
                              QStringLiteral("--duration"), QStringLiteral("10")};
    const Run a = runDtf(args);
    const Run b = runDtf(args);
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(b.exitCode, 0);
    QStringList la = a.out.split(QLatin1Char('\n'));
    QStringList lb = b.out.split(QLatin1Char('\n'));
    QCOMPARE(la.size(), lb.size());
    // The first line ends with the wall-clock time of the run; everything else is identical.
    const QRegularExpression timing(QStringLiteral(R"( in \d+\.\d+ s$)"));
    QVERIFY(timing.match(la[0]).hasMatch());
    la[0].remove(timing);
    lb[0].remove(timing);
    QCOMPARE(la, lb);
    QCOMPARE(poseLines(a.out).size(), std::size_t{20});
}

void TestCli::otherSeedOtherOutput() {
    const Run a = runDtf({QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("5"),
                          QStringLiteral("--duration"), QStringLiteral("2")});
    const Run b = runDtf({QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("6"),
                          QStringLiteral("--duration"), QStringLiteral("2")});
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(b.exitCode, 0);
    const std::vector<PoseLine> pa = poseLines(a.out), pb = poseLines(b.out);
    QCOMPARE(pa.size(), std::size_t{20});
    QCOMPARE(pb.size(), std::size_t{20});
    int differ = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        differ += pa[i].x != pb[i].x || pa[i].y != pb[i].y;
    }
    QCOMPARE(differ, 20);
}

void TestCli::noNoiseFlag() {
    const QStringList base = {QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("5"),
                              QStringLiteral("--duration"), QStringLiteral("5")};
    const Run noisy = runDtf(base);
    const Run quiet = runDtf(base + QStringList{QStringLiteral("--no-noise")});
    const Run quiet2 = runDtf(base + QStringList{QStringLiteral("--no-noise")});
    QCOMPARE(quiet.exitCode, 0);
    const std::vector<PoseLine> pn = poseLines(noisy.out), pq = poseLines(quiet.out),
                                pq2 = poseLines(quiet2.out);
    QCOMPARE(pq.size(), std::size_t{20});
    QCOMPARE(pq2.size(), std::size_t{20});
    bool anyDifferent = false;
    for (std::size_t i = 0; i < pq.size(); ++i) {
        QCOMPARE(pq[i].x, pq2[i].x);
        anyDifferent = anyDifferent || pq[i].x != pn[i].x;
    }
    QVERIFY(anyDifferent);
}

void TestCli::jsonOutput() {
    const QStringList args = {QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("5"),
                              QStringLiteral("--duration"), QStringLiteral("2")};
    const Run r = runDtf(args + QStringList{QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    QVERIFY(doc.isObject());
    const QJsonObject o = doc.object();
    QCOMPARE(o.value(QStringLiteral("format")).toString(), QStringLiteral("dtf-simulation"));
    QCOMPARE(o.value(QStringLiteral("seed")).toInteger(), qint64{5});
    QCOMPARE(o.value(QStringLiteral("robots")).toInt(), 20);
    QCOMPARE(o.value(QStringLiteral("steps")).toInt(), 20);
    const QJsonArray captures = o.value(QStringLiteral("captures")).toArray();
    QVERIFY(!captures.isEmpty());
    const QJsonObject last = captures.last().toObject();
    QCOMPARE(last.value(QStringLiteral("step")).toInt(), 20);
    QCOMPARE(last.value(QStringLiteral("time")).toDouble(), 2.0);
    const QJsonArray poses = last.value(QStringLiteral("poses")).toArray();
    QCOMPARE(poses.size(), qsizetype{20});

    // The same numbers as the text table (printed to 6 decimals).
    const std::vector<PoseLine> text = poseLines(runDtf(args).out);
    QCOMPARE(text.size(), std::size_t{20});
    for (qsizetype i = 0; i < poses.size(); ++i) {
        const QJsonArray p = poses[i].toArray();
        QCOMPARE(p.size(), qsizetype{3});
        const auto& t = text[static_cast<std::size_t>(i)];
        QVERIFY(std::abs(p[0].toDouble() - t.x) <= 5.1e-7);
        QVERIFY(std::abs(p[1].toDouble() - t.y) <= 5.1e-7);
        QVERIFY(std::abs(p[2].toDouble() - t.heading) <= 5.1e-7);
    }
}

void TestCli::jsonCapturesAtSubMissionEnds() {
    const Run r = runDtf({QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("3"),
                          QStringLiteral("--duration"), QStringLiteral("120"), QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonArray captures =
        QJsonDocument::fromJson(r.out.toUtf8()).object().value(QStringLiteral("captures")).toArray();
    QCOMPARE(captures.size(), qsizetype{2});
    QCOMPARE(captures[0].toObject().value(QStringLiteral("step")).toInt(), 600);
    QCOMPARE(captures[1].toObject().value(QStringLiteral("step")).toInt(), 1200);
    QCOMPARE(captures[1].toObject().value(QStringLiteral("poses")).toArray().size(), qsizetype{20});
}

void TestCli::recordingOfARun() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("run.rec"));
    const Run r =
        runDtf({QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("5"),
                QStringLiteral("--duration"), QStringLiteral("2"), QStringLiteral("--record"), path});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    QVERIFY2(r.out.contains(QStringLiteral("recording written to ") + path), qPrintable(r.out));
    const dtf::sim::Recording rec = dtf::sim::Recording::load(path.toStdString());
    QCOMPARE(rec.robotCount, 20);
    QCOMPARE(rec.seed, std::uint64_t{5});
    QCOMPARE(rec.frames.size(), std::size_t{21});
    const std::vector<PoseLine> text = poseLines(r.out);
    QCOMPARE(text.size(), std::size_t{20});
    for (std::size_t i = 0; i < text.size(); ++i) {
        QVERIFY(std::abs(rec.frames.back().robots[i].x - text[i].x) < 1e-5);
        QVERIFY(std::abs(rec.frames.back().robots[i].y - text[i].y) < 1e-5);
    }
    // Only the recording: no temporary file left beside it.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("run.rec")});
}

void TestCli::version() {
    const Run r = runDtf({QStringLiteral("--version")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.startsWith(QStringLiteral("dtf ")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("simulator model ")), qPrintable(r.out));
}

void TestCli::simulateFsm() {
    // Everybody stops: the final poses are the start poses, whatever the seed's noise.
    const QStringList base{QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("4"),
                           QStringLiteral("--duration"), QStringLiteral("3")};
    const Run stop =
        runDtf(base + QStringList{QStringLiteral("--fsm"), QStringLiteral("--nstates 1 --s0 1 --cle0 4")});
    QVERIFY2(stop.exitCode == 0, qPrintable(describe(stop)));
    const Run start = runDtf({QStringLiteral("simulate"), QStringLiteral("--seed"), QStringLiteral("4"),
                              QStringLiteral("--duration"), QStringLiteral("0.1"), QStringLiteral("--fsm"),
                              QStringLiteral("--nstates 1 --s0 1")});
    const auto a = poseLines(stop.out), b = poseLines(start.out);
    QCOMPARE(a.size(), std::size_t{20});
    QCOMPARE(b.size(), std::size_t{20});
    for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(a[i].x, b[i].x);
        QCOMPARE(a[i].y, b[i].y);
    }
    // Exploring robots move.
    const Run explore =
        runDtf(base + QStringList{QStringLiteral("--fsm=--nstates 1 --s0 0 --rwm0 50 --cle0 4")});
    QVERIFY2(explore.exitCode == 0, qPrintable(describe(explore)));
    const auto c = poseLines(explore.out);
    QCOMPARE(c.size(), std::size_t{20});
    QVERIFY(c[0].x != b[0].x || c[0].y != b[0].y);
}

void TestCli::simulateControllerFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("baseline.json"));
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format": "dtf-controller", "version": 1, "kind": "switched", "modules": "chocolate",
                    "first": "--nstates 1 --s0 1", "second": "--nstates 1 --s0 0 --rwm0 10"})");
    }
    const Run r = runDtf({QStringLiteral("simulate"), QStringLiteral("--duration"), QStringLiteral("70"),
                          QStringLiteral("--controller"), path});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    QCOMPARE(poseLines(r.out).size(), std::size_t{20});
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            R"({"format": "dtf-controller", "version": 1, "kind": "switched", "first": "--nstates 1 --s0 1"})");
    }
    const Run bad = runDtf({QStringLiteral("simulate"), QStringLiteral("--controller"), path});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains(path) && bad.err.contains(QStringLiteral("/second: missing")),
             qPrintable(bad.err));
}

void TestCli::fsmExplain() {
    const QString text =
        QStringLiteral("--nstates 2 --s0 4 --att0 3.5 --cle0 0 --n0 1 --n0x0 0 --c0x0 2 --p0x0 0.8 "
                       "--s1 1 --cle1 5 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.1");
    // Quoted as one argument, and AutoMoDe's way: the tokens after "--".
    const Run quoted = runDtf({QStringLiteral("fsm"), QStringLiteral("explain"), text});
    QStringList tokensArgs{QStringLiteral("fsm"), QStringLiteral("explain"), QStringLiteral("--")};
    tokensArgs += text.split(QLatin1Char(' '));
    const Run tokens = runDtf(tokensArgs);
    for (const Run& r : {quoted, tokens}) {
        QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
        QVERIFY2(r.out.contains(QStringLiteral("State s0: attraction to neighbours, alpha 3.5; LEDs off.")),
                 qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("-> s1 on a white floor, with probability 0.8 per step.")),
                 qPrintable(r.out));
        QVERIFY(r.out.contains(QStringLiteral("State s1: stop; LEDs magenta.")));
        QVERIFY(r.out.contains(QStringLiteral("Canonical string: ") + text));
    }
}

void TestCli::fsmExplainRejects() {
    const Run r = runDtf({QStringLiteral("fsm"), QStringLiteral("explain"),
                          QStringLiteral("--nstates 2 --s0 1 --n0 1 --n0x0 1 --c0x0 5 --p0x0 1 --s1 1 --n1 1 "
                                         "--n1x0 0 --c1x0 5 --p1x0 1")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    QVERIFY2(r.err.contains(QStringLiteral("--n0x0 1")) &&
                 r.err.contains(QStringLiteral("state 0, transition 0")),
             qPrintable(r.err));
}

void TestCli::fsmRandomAndParameters() {
    const Run r = runDtf({QStringLiteral("fsm"), QStringLiteral("random"), QStringLiteral("--count"),
                          QStringLiteral("5"), QStringLiteral("--seed"), QStringLiteral("8")});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.trimmed().split(QLatin1Char('\n'));
    QCOMPARE(lines.size(), 5);
    for (const QString& l : lines) {
        const Run e = runDtf({QStringLiteral("fsm"), QStringLiteral("explain"), l});
        QVERIFY2(e.exitCode == 0, qPrintable(describe(e)));
    }
    const Run p = runDtf({QStringLiteral("fsm"), QStringLiteral("parameters"), QStringLiteral("--modules"),
                          QStringLiteral("chocolate")});
    QCOMPARE(p.exitCode, 0);
    QVERIFY(p.out.contains(QStringLiteral("S0 \"--s0 \" c (0, 1, 2, 3, 4, 5) | NumStates > 0")));
}

namespace {
QString mission(const char* name) {
    return QStringLiteral(DTF_MISSIONS_DIR "/") + QString::fromLatin1(name) + ".json";
}

QStringList scoreLines(const QString& out) {
    QStringList lines;
    for (const QString& l : out.split(QLatin1Char('\n'))) {
        if (l.startsWith(QStringLiteral("d")) || l.startsWith(QStringLiteral("L2"))) {
            lines << l;
        }
    }
    return lines;
}
} // namespace

void TestCli::evaluateBaseline() {
    const QStringList args{QStringLiteral("evaluate"),   QStringLiteral("--mission"), mission("AB"),
                           QStringLiteral("--baseline"), QStringLiteral("--runs"),    QStringLiteral("4")};
    const Run one = runDtf(args + QStringList{QStringLiteral("--threads"), QStringLiteral("1")});
    const Run two = runDtf(args + QStringList{QStringLiteral("--threads"), QStringLiteral("2")});
    QVERIFY2(one.exitCode == 0, qPrintable(describe(one)));
    QVERIFY2(two.exitCode == 0, qPrintable(describe(two)));
    const QStringList lines = scoreLines(one.out);
    QCOMPARE(lines.size(), 3);
    QVERIFY(lines[0].startsWith(QStringLiteral("d1 (A) = ")));
    QVERIFY(lines[1].startsWith(QStringLiteral("d2 (B) = ")));
    QCOMPARE(scoreLines(two.out), lines); // the same scores on any number of threads
    QVERIFY(two.out.contains(QStringLiteral("on 2 threads")));
    // A copy of the mission saved elsewhere (no baseline/ beside it) scores the same bundled machines.
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("AB-copy.json"));
    QVERIFY(QFile::copy(mission("AB"), copy));
    const Run elsewhere = runDtf({QStringLiteral("evaluate"), QStringLiteral("--mission"), copy,
                                  QStringLiteral("--baseline"), QStringLiteral("--runs"), QStringLiteral("4"),
                                  QStringLiteral("--threads"), QStringLiteral("1")});
    QVERIFY2(elsewhere.exitCode == 0, qPrintable(describe(elsewhere)));
    QCOMPARE(scoreLines(elsewhere.out), lines);
}

void TestCli::evaluateJson() {
    const Run r = runDtf({QStringLiteral("evaluate"), QStringLiteral("--mission"), mission("C"),
                          QStringLiteral("--fsm"), QStringLiteral("--nstates 1 --s0 5 --rep0 5"),
                          QStringLiteral("--runs"), QStringLiteral("3"), QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(j.value(QStringLiteral("runs")).toInt(), 3);
    const QJsonArray subs = j.value(QStringLiteral("subMissions")).toArray();
    QCOMPARE(subs.size(), 1);
    const QJsonObject c = subs[0].toObject();
    QCOMPARE(c.value(QStringLiteral("mu")).toArray().size(), 80);
    QCOMPARE(c.value(QStringLiteral("muTarget")).toArray().size(), 80);
    QCOMPARE(c.value(QStringLiteral("runs")).toArray().size(), 3);
    QCOMPARE(j.value(QStringLiteral("L2")).toDouble(), c.value(QStringLiteral("d")).toDouble());
}

void TestCli::evaluateRunGivesTheRecordedScore_data() {
    QTest::addColumn<QString>("method");
    for (const char* m : {"mo", "2so", "2so-seq", "manual"}) {
        QTest::newRow(m) << QString::fromLatin1(m);
    }
}

void TestCli::evaluateRunGivesTheRecordedScore() {
    // A committed design of the twelve-mission experiment, scored again from its own folder: its
    // controller on its mission and its score's seeds give the L2 it recorded, to the bit; other seeds
    // another number.
    QFETCH(QString, method);
    const QString folder =
        QStringLiteral(DTF_TESTS_DIR "/../bench/results/twelve-missions/runs/EA/%1/design-1").arg(method);
    const dtf::core::DesignResult recorded = dtf::core::RunFolder(folder.toStdString()).result();
    const Run j =
        runDtf({QStringLiteral("evaluate"), QStringLiteral("--run"), folder, QStringLiteral("--json")});
    QVERIFY2(j.exitCode == 0, qPrintable(describe(j)));
    // The number as printed (shortest round trip), read back to a double.
    const QRegularExpressionMatch l2 =
        QRegularExpression(QStringLiteral("\"L2\": ([-+0-9.eE]+)")).match(j.out);
    QVERIFY2(l2.hasMatch(), qPrintable(j.out));
    const double printed = std::strtod(l2.captured(1).toLatin1().constData(), nullptr);
    QCOMPARE(std::bit_cast<std::uint64_t>(printed), std::bit_cast<std::uint64_t>(recorded.score.l2));
    // Both the run's simulator model and this program's are given.
    QVERIFY2(j.out.contains(QStringLiteral("\"simulatorModel\": 1")), qPrintable(j.out));
    const Run t = runDtf({QStringLiteral("evaluate"), QStringLiteral("--run"), folder});
    QVERIFY2(t.exitCode == 0 && t.out.contains(QStringLiteral("(the seeds of the design's score)")) &&
                 t.out.contains(QStringLiteral("the same seeds: the same")) &&
                 t.out.contains(QStringLiteral("seeds: %1 ").arg(recorded.score.seeds[0])) &&
                 t.out.contains(QStringLiteral("L2     = %1").arg(recorded.score.l2, 0, 'f', 6)),
             qPrintable(describe(t)));
    if (method == QStringLiteral("2so-seq")) {
        QCOMPARE(QString::number(recorded.score.l2, 'f', 4),
                 QStringLiteral("1.2649")); // as the README has it
        // Seeds of one's own: another score, and said so.
        const Run other =
            runDtf({QStringLiteral("evaluate"), QStringLiteral("--run"), folder, QStringLiteral("--seed"),
                    QStringLiteral("1"), QStringLiteral("--runs"), QStringLiteral("10")});
        QVERIFY2(other.exitCode == 0 && other.out.contains(QStringLiteral("on its own seeds")) &&
                     !other.out.contains(QStringLiteral("L2     = 1.264895")),
                 qPrintable(describe(other)));
    }
    // A folder that holds no run is named.
    const Run none =
        runDtf({QStringLiteral("evaluate"), QStringLiteral("--run"), QStringLiteral(DTF_TESTS_DIR)});
    QCOMPARE(none.exitCode, 2);
    QVERIFY2(none.err.contains(QStringLiteral(DTF_TESTS_DIR)), qPrintable(describe(none)));
}

void TestCli::evaluateBadInput_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("named");
    QTest::newRow("no controller") << QStringList{QStringLiteral("--mission"), mission("A")}
                                   << QStringLiteral("--baseline");
    QTest::newRow("missing mission") << QStringList{QStringLiteral("--mission"),
                                                    QStringLiteral("/nonexistent/m.json"),
                                                    QStringLiteral("--baseline")}
                                     << QStringLiteral("/nonexistent/m.json");
    QTest::newRow("bad fsm") << QStringList{QStringLiteral("--mission"), mission("A"),
                                            QStringLiteral("--fsm"), QStringLiteral("--nstates 1 --s0 0")}
                             << QStringLiteral("--rwm0");
    QTest::newRow("zero runs") << QStringList{QStringLiteral("--mission"), mission("A"),
                                              QStringLiteral("--baseline"), QStringLiteral("--runs"),
                                              QStringLiteral("0")}
                               << QStringLiteral("--runs");
}

void TestCli::evaluateBadInput() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, named);
    const Run r = runDtf(QStringList{QStringLiteral("evaluate")} + arguments);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    QVERIFY2(r.err.contains(named), qPrintable(r.err));
}

void TestCli::missionCompose() {
    // A composite of two sub-mission files: both sub-missions in order, 60 s each, the walls turning blue
    // at 60 s; an existing file is never overwritten; a composite given as a part is refused.
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("AD.json"));
    const Run r = runDtf({QStringLiteral("mission"), QStringLiteral("compose"), mission("A"), mission("D"),
                          QStringLiteral("--out"), out});
    QVERIFY2(r.exitCode == 0 && r.out.contains(QStringLiteral("mission AD, 120 s")), qPrintable(describe(r)));
    const dtf::core::Mission m = dtf::core::MissionFile::load(out.toStdString());
    QCOMPARE(m.subMissions.size(), std::size_t{2});
    QCOMPARE(m.subMissions[0].label, std::string("A"));
    QCOMPARE(m.subMissions[1].end, 120.0);
    const Run again = runDtf({QStringLiteral("mission"), QStringLiteral("compose"), mission("A"),
                              mission("D"), QStringLiteral("--out"), out});
    QVERIFY2(again.exitCode == 2 && again.err.contains(QStringLiteral("exists")),
             qPrintable(describe(again)));
    const Run pair = runDtf({QStringLiteral("mission"), QStringLiteral("compose"), mission("AB"),
                             mission("D"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x.json"))});
    QVERIFY2(pair.exitCode == 2 && pair.err.contains(QStringLiteral("two single sub-missions")),
             qPrintable(describe(pair)));
    // The bundled missions beyond the paper's twelve are such composites.
    QCOMPARE(dtf::core::MissionFile::load(mission("AD").toStdString()).name, std::string("AD"));
}

void TestCli::reportJoinsFolders() {
    // The committed twelve-mission designs and the warm-started ones in one table: a column each for the
    // cold and the warm DTF-2SO-seq, the designs of both counted, nothing written.
    const QString results = QStringLiteral(DTF_TESTS_DIR "/../bench/results");
    const Run r = runDtf({QStringLiteral("report"), results + QStringLiteral("/twelve-missions"),
                          results + QStringLiteral("/warm-start")});
    QVERIFY2(r.exitCode == 0 && r.err.isEmpty(), qPrintable(describe(r)));
    QVERIFY2(
        r.out.contains(QStringLiteral("DTF-2SO-seq (warm)")) &&
            r.out.contains(QStringLiteral(" against DTF-2SO: shift")) &&
            r.out.contains(QStringLiteral("Holm p")) &&
            r.out.contains(QStringLiteral(" missions in one test (signed-rank, stratified by mission): ")),
        qPrintable(r.out));
    QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("# \\d+ designs of \\d+ missions"))),
             qPrintable(r.out));
    // --csv writes the pooled table's results.csv, its method column naming the variant; --markdown the
    // median table and the comparisons, a row of EA in each.
    QTemporaryDir dir;
    const QString csvFile = dir.filePath(QStringLiteral("ea.csv"));
    const QString markdownFile = dir.filePath(QStringLiteral("ea.md"));
    const Run csv =
        runDtf({QStringLiteral("report"), results + QStringLiteral("/twelve-missions"),
                results + QStringLiteral("/warm-start"), QStringLiteral("--missions"), QStringLiteral("EA"),
                QStringLiteral("--csv"), csvFile, QStringLiteral("--markdown"), markdownFile});
    QVERIFY2(csv.exitCode == 0, qPrintable(describe(csv)));
    const QRegularExpressionMatch designs =
        QRegularExpression(QStringLiteral("# (\\d+) designs of 1 missions")).match(csv.out);
    QVERIFY2(designs.hasMatch(), qPrintable(csv.out));
    const QString rows = readAll(csvFile);
    QCOMPARE(rows.count(QStringLiteral(",final,")), designs.captured(1).toInt());
    QVERIFY(rows.contains(QStringLiteral("\nEA,2so-seq+warm,1,final,")) &&
            rows.contains(QStringLiteral("\nEA,2so-seq,1,final,")));
    const QString markdown = readAll(markdownFile);
    QVERIFY2(
        markdown.contains(QStringLiteral("| mission | DTF-MO | DTF-2SO | DTF-2SO-seq | DTF-2SO-seq (warm) | "
                                         "manual |\n| --- | ---: |")) &&
            markdown.count(QStringLiteral("\n| EA | ")) == 2 &&
            markdown.contains(QStringLiteral(" against DTF-2SO |")) &&
            markdown.contains(QStringLiteral("\n| all missions | - | - | - | - |\n")),
        qPrintable(markdown));
    QVERIFY2(!csv.out.contains(QStringLiteral("missions in one test")), qPrintable(csv.out)); // one mission
    // A file that cannot be written: an error naming the option.
    const Run unwritable =
        runDtf({QStringLiteral("report"), results + QStringLiteral("/warm-start"),
                QStringLiteral("--markdown"), dir.filePath(QStringLiteral("no/such/dir.md"))});
    QCOMPARE(unwritable.exitCode, 2);
    QVERIFY2(unwritable.err.contains(QStringLiteral("--markdown: ")), qPrintable(describe(unwritable)));
    const Run none = runDtf({QStringLiteral("report"), QStringLiteral(DTF_TESTS_DIR "/data")});
    QCOMPARE(none.exitCode, 2);
}

void TestCli::missionCheck() {
    const Run ok = runDtf({QStringLiteral("mission"), QStringLiteral("check"), mission("DE")});
    QVERIFY2(ok.exitCode == 0, qPrintable(describe(ok)));
    QVERIFY(ok.out.contains(QStringLiteral("a valid mission DE, 120 s, 2 sub-missions")));
    QVERIFY(ok.out.contains(
        QStringLiteral("D until 60 s, 5 demonstrations: aggregate in the left black triangle")));
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "dtf-mission", "version": "1.0", "arena": {"kind": "paper-hexagon"}, "duration": 60,
                "subMissions": []})");
    f.close();
    const Run r = runDtf({QStringLiteral("mission"), QStringLiteral("check"), bad});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(bad + QStringLiteral(": /subMissions: a mission needs at least one sub-mission")),
             qPrintable(r.err));
}

void TestCli::missionFeatures() {
    const Run r = runDtf(
        {QStringLiteral("mission"), QStringLiteral("features"), mission("E"), QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(j.value(QStringLiteral("labels")).toArray().size(), 80);
    const QJsonObject e = j.value(QStringLiteral("subMissions")).toArray()[0].toObject();
    QCOMPARE(e.value(QStringLiteral("demonstrations")).toArray().size(), 5);
    // E's robots all stand in the right triangle: its 20 features are 1 in every demonstration.
    QCOMPARE(e.value(QStringLiteral("target")).toArray()[20].toDouble(), 1.0);
    QCOMPARE(e.value(QStringLiteral("target")).toArray()[39].toDouble(), 1.0);
    const Run text = runDtf({QStringLiteral("mission"), QStringLiteral("features"), mission("E")});
    QVERIFY(text.out.contains(QStringLiteral("right triangle 20")));
}

void TestCli::simulateMission() {
    const Run r = runDtf({QStringLiteral("simulate"), QStringLiteral("--mission"), mission("CD"),
                          QStringLiteral("--baseline"), QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    const QJsonArray captures =
        QJsonDocument::fromJson(r.out.toUtf8()).object().value(QStringLiteral("captures")).toArray();
    QVERIFY(captures.size() >= 2);
    QCOMPARE(captures[0].toObject().value(QStringLiteral("step")).toInt(), 600);
    QCOMPARE(captures[1].toObject().value(QStringLiteral("step")).toInt(), 1200);
}

void TestCli::leadInMissionRunsAsInThePoolAndTheReplay() {
    // DTF-2SO-seq's second loop as a mission file: E of short DE after a lead-in of D run by an exploring
    // machine. `dtf evaluate` and `dtf simulate` run it as the design's pool and the replay do, seed for
    // seed: from where the lead-in leaves the swarm, the lead-in's machine until blue, then the designed one.
    namespace sim = dtf::sim;
    const dtf::core::Mission de = dtf::test::shortDE();
    dtf::core::Mission m = de.alone(1);
    const dtf::core::Mission before = de.alone(0);
    m.leadIn = dtf::core::LeadIn{dtf::core::parseFsmString("--nstates 1 --s0 0 --rwm0 50 --cle0 4"),
                                 before.walls, before.start, before.duration};
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("E-after-D.json"));
    dtf::core::MissionFile::save(m, file.toStdString());
    const char* const fsm = "--nstates 1 --s0 1"; // stop
    dtf::core::ControllerDescription designed;
    designed.first = dtf::core::parseFsmString(fsm);

    const Run e = runDtf({QStringLiteral("evaluate"), QStringLiteral("--mission"), file,
                          QStringLiteral("--fsm"), QString::fromLatin1(fsm), QStringLiteral("--runs"),
                          QStringLiteral("3"), QStringLiteral("--seed"), QStringLiteral("4"),
                          QStringLiteral("--threads"), QStringLiteral("2"), QStringLiteral("--json")});
    QVERIFY2(e.exitCode == 0, qPrintable(describe(e)));
    // nlohmann reads back the doubles dtf printed exactly.
    const nlohmann::json j = nlohmann::json::parse(e.out.toStdString());
    const std::vector<std::uint64_t> seeds = j["seeds"].get<std::vector<std::uint64_t>>();
    QCOMPARE(seeds.size(), std::size_t{3});
    dtf::core::LocalSimulationPool pool(2);
    const int id = pool.addMission(dtf::core::MissionFile::load(file.toStdString()));
    std::vector<dtf::core::SimulationJob> jobs;
    for (const std::uint64_t seed : seeds) {
        jobs.push_back({id, designed, seed});
    }
    const std::vector<dtf::core::RunFeatures> pooled = pool.run(jobs);
    for (std::size_t k = 0; k < seeds.size(); ++k) {
        QVERIFY2(j["subMissions"][0]["runs"][k]["features"].get<std::vector<double>>() == pooled[k][0],
                 qPrintable(QStringLiteral("run %1").arg(k)));
    }
    // Without the switch (the designed machine alone from the lead-in's poses) the runs would differ.
    dtf::core::MissionRun run(m);
    sim::Simulation alone(m.arena(), run.settings(seeds[0]), designed.factory());
    alone.run();
    std::vector<sim::Vec2> at;
    for (const sim::Pose& p : alone.poses()) {
        at.push_back(p.position);
    }
    QVERIFY(dtf::core::FeatureMap::of(at, m.floor) != pooled[0][0]);

    // One run of the first seed: `dtf simulate` ends where the pool's run and the replay end, and its
    // recording is the replay's.
    const QString seed = QString::number(seeds[0]);
    const QString recording = dir.filePath(QStringLiteral("run.dtfrec"));
    const Run r =
        runDtf({QStringLiteral("simulate"), QStringLiteral("--mission"), file, QStringLiteral("--fsm"),
                QString::fromLatin1(fsm), QStringLiteral("--seed"), seed, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    const nlohmann::json captures = nlohmann::json::parse(r.out.toStdString())["captures"];
    QCOMPARE(captures.size(), std::size_t{1});
    QCOMPARE(captures[0]["step"].get<int>(), 60);
    std::vector<sim::Vec2> positions;
    for (const nlohmann::json& p : captures[0]["poses"]) {
        positions.push_back({p[0].get<double>(), p[1].get<double>()});
    }
    QVERIFY(dtf::core::FeatureMap::of(positions, m.floor) == pooled[0][0]);
    const sim::Recording replay = dtf::core::recordRun(m, designed, seeds[0]);
    const std::vector<sim::Pose> lead = run.leadInPoses(seeds[0]);
    QCOMPARE(replay.frames.front().robots.size(), lead.size());
    for (std::size_t i = 0; i < lead.size(); ++i) {
        QCOMPARE(replay.frames.front().robots[i].x, static_cast<float>(lead[i].position.x));
        QCOMPARE(replay.frames.back().robots[i].x, static_cast<float>(positions[i].x));
        QCOMPARE(replay.frames.back().robots[i].y, static_cast<float>(positions[i].y));
    }
    const Run rec = runDtf({QStringLiteral("simulate"), QStringLiteral("--mission"), file,
                            QStringLiteral("--fsm"), QString::fromLatin1(fsm), QStringLiteral("--seed"), seed,
                            QStringLiteral("--record"), recording});
    QVERIFY2(rec.exitCode == 0, qPrintable(describe(rec)));
    const sim::Recording recorded = sim::Recording::load(recording.toStdString());
    QCOMPARE(recorded.frames.size(), replay.frames.size());
    for (std::size_t f = 0; f < replay.frames.size(); f += 10) {
        for (std::size_t i = 0; i < lead.size(); ++i) {
            QCOMPARE(recorded.frames[f].robots[i].x, replay.frames[f].robots[i].x);
            QCOMPARE(recorded.frames[f].robots[i].state, replay.frames[f].robots[i].state);
        }
    }
}

namespace {
QString tuneData(const char* name) {
    return QStringLiteral(DTF_TESTS_DIR "/data/tune/") + QString::fromLatin1(name);
}

QJsonObject jsonObject(const QString& path) {
    return QJsonDocument::fromJson(readAll(path).toUtf8()).object();
}
} // namespace

void TestCli::tuneScenario() {
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("run.log"));
    const Run r = runDtf({QStringLiteral("tune"), QStringLiteral("--scenario"), tuneData("scenario.txt"),
                          QStringLiteral("--log"), log, QStringLiteral("--quiet"), QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QVERIFY(j.value(QStringLiteral("experiments")).toInt() <= 400);
    const QJsonArray elites = j.value(QStringLiteral("elites")).toArray();
    QVERIFY(!elites.isEmpty());
    const QJsonObject best = elites[0].toObject().value(QStringLiteral("values")).toObject();
    QCOMPARE(best.value(QStringLiteral("algo")).toString(),
             QStringLiteral("b")); // the 2-point penalty is found
    QVERIFY(std::abs(best.value(QStringLiteral("n")).toString().toDouble() - 7.0) <= 2.0);
    // The log holds every experiment, one JSON line each.
    QCOMPARE(readAll(log).count(QLatin1Char('\n')), j.value(QStringLiteral("experiments")).toInt());
    // The text output is irace's.
    const Run text = runDtf({QStringLiteral("tune"), QStringLiteral("--scenario"), tuneData("scenario.txt"),
                             QStringLiteral("--log"), dir.filePath(QStringLiteral("text.log")),
                             QStringLiteral("--quiet")});
    QVERIFY(text.out.contains(
        QStringLiteral("# Best configurations as commandlines (first number is the configuration ID")));
}

void TestCli::tuneKilledAndResumed() {
    QTemporaryDir dir;
    const QString whole = dir.filePath(QStringLiteral("whole.log"));
    const QString cut = dir.filePath(QStringLiteral("cut.log"));
    const QStringList base{QStringLiteral("tune"),    QStringLiteral("--scenario"), tuneData("scenario.txt"),
                           QStringLiteral("--quiet"), QStringLiteral("--json"),     QStringLiteral("--log")};
    const Run a = runDtf(base + QStringList{whole});
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    QProcess p;
    p.setProgram(QStringLiteral(DTF_EXECUTABLE));
    p.setArguments(base + QStringList{cut});
    p.start();
    QVERIFY(p.waitForStarted());
    for (int i = 0; i < 600 && readAll(cut).count(QLatin1Char('\n')) < 150; ++i) {
        QTest::qWait(10);
    }
    p.kill(); // SIGKILL, in the middle of the run
    p.waitForFinished();
    const int before = readAll(cut).count(QLatin1Char('\n'));
    const int total =
        QJsonDocument::fromJson(a.out.toUtf8()).object().value(QStringLiteral("experiments")).toInt();
    QVERIFY2(before >= 150 && before < total, qPrintable(QString("%1 of %2").arg(before).arg(total)));
    const Run again = runDtf(base + QStringList{cut});
    QCOMPARE(again.exitCode, 2); // the log exists: resuming must be asked for
    QVERIFY(again.err.contains(QStringLiteral("--resume")));
    const Run b = runDtf(base + QStringList{cut, QStringLiteral("--resume")});
    QVERIFY2(b.exitCode == 0, qPrintable(describe(b)));
    const QJsonObject ja = QJsonDocument::fromJson(a.out.toUtf8()).object();
    const QJsonObject jb = QJsonDocument::fromJson(b.out.toUtf8()).object();
    QCOMPARE(jb.value(QStringLiteral("elites")), ja.value(QStringLiteral("elites")));
    QCOMPARE(readAll(cut), readAll(whole));
}

void TestCli::tuneBadInput_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("parameters");
    QTest::addColumn<QString>("named");
    const QString params = readAll(tuneData("parameters.txt"));
    QTest::newRow("scenario syntax") << QStringLiteral("parameterFile \"p.txt\"\n") << params
                                     << QStringLiteral("scenario.txt:1: expected `name = value`");
    QTest::newRow("no budget") << QStringLiteral("parameterFile = \"p.txt\"\ntargetRunner = \"r\"\n")
                               << params << QStringLiteral("no maxExperiments");
    QTest::newRow("parameter syntax")
        << QString() << QStringLiteral("x \"--x \" r (-5, 5)\nn \"--n\" i 0 20\n")
        << QStringLiteral("p.txt:2: expected the domain");
    QTest::newRow("unknown parameter")
        << QString() << QStringLiteral("x \"--x \" r (-5, 5) | algo == \"b\"\n")
        << QStringLiteral("p.txt:1: parameter x: \"algo\"");
    QTest::newRow("empty domain") << QString() << QStringLiteral("x \"--x \" c ()\n")
                                  << QStringLiteral("p.txt:1: parameter x: empty domain");
    QTest::newRow("budget too small")
        << QStringLiteral("parameterFile = \"p.txt\"\ntargetRunner = \"r\"\ntrainInstancesFile = "
                          "\"i.txt\"\nmaxExperiments = 50\n")
        << params << QStringLiteral("too small");
}

void TestCli::tuneBadInput() {
    QFETCH(QString, scenario);
    QFETCH(QString, parameters);
    QFETCH(QString, named);
    QTemporaryDir dir;
    const auto write = [&](const QString& name, const QString& text) {
        QFile f(dir.filePath(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text.toUtf8());
    };
    write(QStringLiteral("scenario.txt"),
          scenario.isEmpty()
              ? QStringLiteral(
                    "parameterFile = \"p.txt\"\ntargetRunner = \"r\"\ntrainInstancesFile = \"i.txt\"\n"
                    "maxExperiments = 500\n")
              : scenario);
    write(QStringLiteral("p.txt"), parameters);
    write(QStringLiteral("i.txt"), QStringLiteral("a\nb\n"));
    const Run r = runDtf(
        {QStringLiteral("tune"), QStringLiteral("--scenario"), dir.filePath(QStringLiteral("scenario.txt"))});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    QVERIFY2(r.err.contains(named), qPrintable(r.err));
}

void TestCli::tuneForbiddenInitialAndTesting() {
    // A scenario with a forbidden file, two initial configurations (one the optimum), test instances.
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("full.log"));
    const Run r = runDtf({QStringLiteral("tune"), QStringLiteral("--scenario"), tuneData("scenario-full.txt"),
                          QStringLiteral("--log"), log, QStringLiteral("--quiet")});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    // No forbidden configuration, (algo == "b") & (n > 12), in the experiment log; the initial ones first.
    const QStringList lines = readAll(log).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY(lines.size() > 300);
    int b = 0; // configurations of algo b (the log gives a configuration's switches where it first runs)
    for (const QString& line : lines) {
        const QJsonObject x = QJsonDocument::fromJson(line.toUtf8()).object();
        if (!x.contains(QStringLiteral("switches"))) {
            continue;
        }
        const QString switches = x.value(QStringLiteral("switches")).toString();
        const QStringList w = switches.split(QLatin1Char(' '));
        const int n = w.at(w.indexOf(QStringLiteral("--n")) + 1).toInt();
        const bool isB = w.contains(QStringLiteral("b"));
        b += isB;
        QVERIFY2(!(isB && n > 12), qPrintable(line));
    }
    QVERIFY2(b > 20, qPrintable(QString::number(b))); // the rule had configurations to act on
    const QJsonObject first = QJsonDocument::fromJson(lines[0].toUtf8()).object();
    const QJsonObject second = QJsonDocument::fromJson(lines[1].toUtf8()).object();
    QCOMPARE(first.value(QStringLiteral("configuration")).toInt(), 1);
    QCOMPARE(first.value(QStringLiteral("switches")).toString(),
             QStringLiteral("--x 1.3 --n 7 --algo b --y 0.2"));
    QCOMPARE(second.value(QStringLiteral("configuration")).toInt(), 2);
    QCOMPARE(second.value(QStringLiteral("switches")).toString(), QStringLiteral("--x -4 --n 18 --algo a"));
    // The testing phase, printed as irace prints it.
    QVERIFY2(r.out.contains(QStringLiteral("\n\n# Testing of elite configurations: 2 \n# Testing iteration "
                                           "configurations: FALSE \n")),
             qPrintable(r.out));
    QVERIFY(r.out.contains(QStringLiteral(" UTC: Testing configurations (in no particular order): ")));
    QVERIFY(r.out.contains(QStringLiteral(
        " UTC: Testing results (column number is configuration ID in no particular order):\n")));
    QVERIFY(r.out.contains(QStringLiteral("\n1t ")) && r.out.contains(QStringLiteral("\n3t ")));
    QVERIFY(r.out.contains(QStringLiteral(" UTC: Finished testing\n")));
    // The same in JSON: one cost per test instance and tested elite.
    const Run j = runDtf({QStringLiteral("tune"), QStringLiteral("--scenario"), tuneData("scenario-full.txt"),
                          QStringLiteral("--log"), dir.filePath(QStringLiteral("j.log")),
                          QStringLiteral("--quiet"), QStringLiteral("--json")});
    QVERIFY2(j.exitCode == 0, qPrintable(describe(j)));
    const QJsonObject testing =
        QJsonDocument::fromJson(j.out.toUtf8()).object().value(QStringLiteral("testing")).toObject();
    QCOMPARE(testing.value(QStringLiteral("instances")).toArray().size(), 3);
    const int tested = static_cast<int>(testing.value(QStringLiteral("configurations")).toArray().size());
    QVERIFY(tested >= 1 && tested <= 2);
    for (const QJsonValue& row : testing.value(QStringLiteral("costs")).toArray()) {
        QCOMPARE(row.toArray().size(), tested);
    }
}

void TestCli::tuneRefusesUnsupportedOptions() {
    QTemporaryDir dir;
    for (const char* name : {"parameters.txt", "instances.txt", "target-runner"}) {
        QVERIFY(QFile::copy(tuneData(name), dir.filePath(QString::fromLatin1(name))));
    }
    const QString scenario = dir.filePath(QStringLiteral("scenario.txt"));
    QFile f(scenario);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("parameterFile = \"./parameters.txt\"\ntargetRunner = \"./target-runner\"\n"
            "trainInstancesFile = \"./instances.txt\"\nmaxExperiments = 400\nmaxTime = 3600\n"
            "capping = TRUE\nlogFile = \"./irace.Rdata\"\n");
    f.close();
    const QStringList args{
        QStringLiteral("tune"),    QStringLiteral("--scenario"), scenario,
        QStringLiteral("--quiet"), QStringLiteral("--log"),      dir.filePath(QStringLiteral("run.log"))};
    const Run refused = runDtf(args);
    QCOMPARE(refused.exitCode, 2);
    const QStringList said = refused.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(said.size(), 3); // one line per option set to what dtf does not do, then what to do
    QVERIFY2(said[0].contains(QStringLiteral("scenario.txt:5: maxTime = 3600: dtf does not support it (")),
             qPrintable(said[0]));
    QVERIFY2(said[1].contains(QStringLiteral("scenario.txt:6: capping = TRUE: dtf does not support it (")),
             qPrintable(said[1]));
    QVERIFY(said[2].contains(QStringLiteral("--ignore-unsupported")));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("run.log")))); // nothing ran
    const Run warned = runDtf(args + QStringList{QStringLiteral("--ignore-unsupported")});
    QVERIFY2(warned.exitCode == 0, qPrintable(describe(warned)));
    QVERIFY(warned.err.contains(QStringLiteral("warning: ")) &&
            warned.err.contains(QStringLiteral("maxTime")));
    // An option irace does not know is an error, --ignore-unsupported or not.
    QVERIFY(f.open(QIODevice::Append));
    f.write("maxExperiment = 300\n");
    f.close();
    const Run unknown = runDtf(args + QStringList{QStringLiteral("--ignore-unsupported")});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains(QStringLiteral("scenario.txt:8: unknown option \"maxExperiment\"")),
             qPrintable(unknown.err));
}

void TestCli::tuneDropsForbiddenInitialConfigurations() {
    QTemporaryDir dir;
    for (const char* name : {"parameters.txt", "instances.txt", "target-runner", "configurations.txt"}) {
        QVERIFY(QFile::copy(tuneData(name), dir.filePath(QString::fromLatin1(name))));
    }
    QFile forbidden(dir.filePath(QStringLiteral("forbidden.txt")));
    QVERIFY(forbidden.open(QIODevice::WriteOnly));
    forbidden.write("# the far one\nx < -3\n");
    forbidden.close();
    QFile f(dir.filePath(QStringLiteral("scenario.txt")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("parameterFile = \"./parameters.txt\"\ntargetRunner = \"./target-runner\"\n"
            "trainInstancesFile = \"./instances.txt\"\nmaxExperiments = 400\nforbiddenFile = "
            "\"./forbidden.txt\"\n"
            "configurationsFile = \"./configurations.txt\"\n");
    f.close();
    const QString log = dir.filePath(QStringLiteral("run.log"));
    const Run r = runDtf({QStringLiteral("tune"), QStringLiteral("--scenario"), f.fileName(),
                          QStringLiteral("--quiet"), QStringLiteral("--log"), log});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(QStringLiteral("warning: ") + dir.filePath(QStringLiteral("configurations.txt")) +
                            QStringLiteral(":4: the initial configuration is forbidden by ") +
                            dir.filePath(QStringLiteral("forbidden.txt")) +
                            QStringLiteral(":2 (x < -3); dropped")),
             qPrintable(r.err));
    const QJsonObject first =
        QJsonDocument::fromJson(readAll(log).split(QLatin1Char('\n')).first().toUtf8()).object();
    QCOMPARE(first.value(QStringLiteral("switches")).toString(),
             QStringLiteral("--x 1.3 --n 7 --algo b --y 0.2"));
    QVERIFY(!readAll(log).contains(QStringLiteral("--x -4 ")));
}

namespace {
/// Mission DE at a tenth of its length (6 s + 6 s, the walls switching at 6 s), written to `path`.
void writeShortDE(const QString& path) {
    QJsonObject m = jsonObject(QStringLiteral(DTF_MISSIONS_DIR "/DE.json"));
    m[QStringLiteral("duration")] = 12.0;
    QJsonArray subs = m[QStringLiteral("subMissions")].toArray();
    for (int k = 0; k < 2; ++k) {
        QJsonObject sub = subs[k].toObject();
        sub[QStringLiteral("end")] = 6.0 * (k + 1);
        subs[k] = sub;
    }
    m[QStringLiteral("subMissions")] = subs;
    QJsonObject arena = m[QStringLiteral("arena")].toObject();
    QJsonArray walls = arena[QStringLiteral("walls")].toArray();
    for (int i = 0; i < walls.size(); ++i) {
        QJsonObject e = walls[i].toObject();
        if (e[QStringLiteral("from")].toDouble() > 0.0) {
            e[QStringLiteral("from")] = 6.0;
        }
        walls[i] = e;
    }
    arena[QStringLiteral("walls")] = walls;
    m[QStringLiteral("arena")] = arena;
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(m).toJson());
}

QStringList tinyDesign(const QString& mission, const QString& method, const QString& out) {
    return {QStringLiteral("design"),
            QStringLiteral("--mission"),
            mission,
            QStringLiteral("--method"),
            method,
            QStringLiteral("--iterations"),
            QStringLiteral("2"),
            QStringLiteral("--budget"),
            QStringLiteral("60"),
            QStringLiteral("--race-iterations"),
            QStringLiteral("1"),
            QStringLiteral("--estimation-runs"),
            QStringLiteral("2"),
            QStringLiteral("--score-runs"),
            QStringLiteral("2"),
            QStringLiteral("--threads"),
            QStringLiteral("2"),
            QStringLiteral("--out"),
            out};
}
} // namespace

void TestCli::designBadInput_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("named");
    const QString ab = QStringLiteral(DTF_MISSIONS_DIR "/AB.json");
    const QString a = QStringLiteral(DTF_MISSIONS_DIR "/A.json");
    const auto design = [](const QString& mission, const QString& method, const QStringList& more = {}) {
        return QStringList{QStringLiteral("design"), QStringLiteral("--mission"), mission,
                           QStringLiteral("--method"), method} +
               more;
    };
    QTest::newRow("unknown method") << design(ab, QStringLiteral("mo2"))
                                    << QStringLiteral("unknown method \"mo2\"");
    QTest::newRow("one sub-mission, composite method")
        << design(a, QStringLiteral("2so")) << QStringLiteral("mission A has 1");
    QTest::newRow("budget below one race")
        << design(ab, QStringLiteral("mo"), {QStringLiteral("--budget"), QStringLiteral("1000")})
        << QStringLiteral("below one race");
    QTest::newRow("no mission") << QStringList{QStringLiteral("design"), QStringLiteral("--method"),
                                               QStringLiteral("mo")}
                                << QStringLiteral("needs --mission");
    QTest::newRow("missing mission file")
        << design(QStringLiteral("/nonexistent/XY.json"), QStringLiteral("mo"))
        << QStringLiteral("/nonexistent/XY.json");
    QTest::newRow("resume of nothing") << QStringList{QStringLiteral("design"), QStringLiteral("--resume"),
                                                      QStringLiteral("/nonexistent/run")}
                                       << QStringLiteral("holds no design run");
    QTest::newRow("bad budget") << design(ab, QStringLiteral("mo"),
                                          {QStringLiteral("--budget"), QStringLiteral("lots")})
                                << QStringLiteral("--budget");
}

void TestCli::designBadInput() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, named);
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("run"));
    if (!arguments.contains(QStringLiteral("--resume"))) {
        arguments << QStringLiteral("--out") << out;
    }
    const Run r = runDtf(arguments);
    QVERIFY2(r.exitCode == 2, qPrintable(describe(r)));
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    QVERIFY2(r.err.contains(named), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(out)); // nothing written
}

void TestCli::designRefusesAFolderHoldingAnotherRun() {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("run"));
    const QString de = QStringLiteral(DTF_MISSIONS_DIR "/DE.json");
    const Run first =
        runDtf({QStringLiteral("design"), QStringLiteral("--mission"), de, QStringLiteral("--method"),
                QStringLiteral("manual"), QStringLiteral("--score-runs"), QStringLiteral("2"),
                QStringLiteral("--out"), out});
    QVERIFY2(first.exitCode == 0, qPrintable(describe(first)));
    QVERIFY2(first.out.startsWith(QStringLiteral("manual on DE, seed 1: L2 ")), qPrintable(first.out));
    const QString result = readAll(out + QStringLiteral("/result.json"));
    const Run second =
        runDtf({QStringLiteral("design"), QStringLiteral("--mission"), de, QStringLiteral("--method"),
                QStringLiteral("mo"), QStringLiteral("--out"), out});
    QCOMPARE(second.exitCode, 2);
    QVERIFY2(second.err.contains(QStringLiteral("holds another run")) &&
                 second.err.contains(QStringLiteral("--resume")),
             qPrintable(second.err));
    QCOMPARE(readAll(out + QStringLiteral("/result.json")), result);
    // Resuming a finished run prints its summary again and changes nothing.
    const Run again = runDtf({QStringLiteral("design"), QStringLiteral("--resume"), out});
    QVERIFY2(again.exitCode == 0 && again.out.startsWith(QStringLiteral("manual on DE")),
             qPrintable(describe(again)));
    QCOMPARE(readAll(out + QStringLiteral("/result.json")), result);
}

void TestCli::designFolderInUseIsRefused() {
    // While one process designs into a folder, a second one (--resume) is refused at once, naming the
    // holder; once the holder is killed its lock is gone and the run resumes.
    QTemporaryDir dir;
    const QString mission = dir.filePath(QStringLiteral("DE-short.json"));
    writeShortDE(mission);
    const QString out = dir.filePath(QStringLiteral("run"));
    QStringList arguments = tinyDesign(mission, QStringLiteral("mo"), out);
    arguments[arguments.indexOf(QStringLiteral("--budget")) + 1] = QStringLiteral("3000");
    QProcess p;
    p.setProgram(QStringLiteral(DTF_EXECUTABLE));
    p.setArguments(arguments);
    p.start();
    QVERIFY(p.waitForStarted());
    const QString race = out + QStringLiteral("/races/loop-1-iteration-1.jsonl");
    for (int i = 0; i < 3000 && readAll(race).count(QLatin1Char('\n')) < 1; ++i) {
        QTest::qWait(10);
    }
    QVERIFY(p.state() == QProcess::Running);
    const Run second = runDtf({QStringLiteral("design"), QStringLiteral("--resume"), out});
    QCOMPARE(second.exitCode, 2);
    QVERIFY2(second.err.contains(QStringLiteral("is in use by process %1 on host").arg(p.processId())),
             qPrintable(describe(second)));
    p.kill(); // SIGKILL: no chance to unlock
    p.waitForFinished();
    QVERIFY(!QFileInfo::exists(out + QStringLiteral("/result.json")));
    const Run third =
        runDtf({QStringLiteral("design"), QStringLiteral("--resume"), out, QStringLiteral("--quiet")});
    QVERIFY2(third.exitCode == 0, qPrintable(describe(third)));
    QVERIFY(QFileInfo::exists(out + QStringLiteral("/result.json")));
}

void TestCli::designKilledInSecondIterationResumes() {
    QTemporaryDir dir;
    const QString mission = dir.filePath(QStringLiteral("DE-short.json"));
    writeShortDE(mission);
    const QString whole = dir.filePath(QStringLiteral("whole")), cut = dir.filePath(QStringLiteral("cut"));
    const Run a = runDtf(tinyDesign(mission, QStringLiteral("mo"), whole));
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    QVERIFY2(a.out.startsWith(QStringLiteral("DTF-MO on DE, seed 1: L2 ")), qPrintable(a.out));
    QVERIFY2(a.err.contains(QStringLiteral("iteration 2/2")) && a.err.contains(QStringLiteral("experiments")),
             qPrintable(a.err)); // the progress line

    QProcess p;
    p.setProgram(QStringLiteral(DTF_EXECUTABLE));
    p.setArguments(tinyDesign(mission, QStringLiteral("mo"), cut));
    p.start();
    QVERIFY(p.waitForStarted());
    // Kill once the second iteration's race has run a few experiments.
    const QString race = cut + QStringLiteral("/races/loop-1-iteration-2.jsonl");
    for (int i = 0; i < 3000 && readAll(race).count(QLatin1Char('\n')) < 12; ++i) {
        QTest::qWait(10);
    }
    p.kill(); // SIGKILL
    p.waitForFinished();
    QVERIFY(!QFileInfo::exists(cut + QStringLiteral("/result.json")));
    QCOMPARE(readAll(cut + QStringLiteral("/iterations.jsonl")).count(QLatin1Char('\n')),
             2); // iterations 0, 1
    const Run b = runDtf({QStringLiteral("design"), QStringLiteral("--resume"), cut,
                          QStringLiteral("--threads"), QStringLiteral("1")});
    QVERIFY2(b.exitCode == 0, qPrintable(describe(b)));
    QCOMPARE(readAll(cut + QStringLiteral("/result.json")), readAll(whole + QStringLiteral("/result.json")));
    QCOMPARE(readAll(cut + QStringLiteral("/iterations.jsonl")),
             readAll(whole + QStringLiteral("/iterations.jsonl")));
    QCOMPARE(readAll(cut + QStringLiteral("/controller.json")),
             readAll(whole + QStringLiteral("/controller.json")));
}

void TestCli::warmStartIsWrittenAndKept() {
    // --warm-start goes into the run's settings (and a resumed run keeps the file's, so it is refused
    // there); the manual baseline races nothing to start warm; an experiment passes it to its racing designs.
    QTemporaryDir dir;
    const QString mission = dir.filePath(QStringLiteral("DE-short.json"));
    writeShortDE(mission);
    const QString out = dir.filePath(QStringLiteral("run"));
    const Run a = runDtf(tinyDesign(mission, QStringLiteral("mo"), out) << QStringLiteral("--warm-start"));
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    QVERIFY(dtf::core::RunFolder(out.toStdString()).settings().warmStart);
    const Run b =
        runDtf({QStringLiteral("design"), QStringLiteral("--resume"), out, QStringLiteral("--warm-start")});
    QCOMPARE(b.exitCode, 2);
    QVERIFY2(b.err.contains(QStringLiteral("--warm-start")), qPrintable(describe(b)));
    const Run c = runDtf(tinyDesign(mission, QStringLiteral("manual"), dir.filePath(QStringLiteral("manual")))
                         << QStringLiteral("--warm-start"));
    QCOMPARE(c.exitCode, 2);
    QVERIFY2(c.err.contains(QStringLiteral("--warm-start needs a method that races")),
             qPrintable(describe(c)));
    // Without --method, the recommended method as it is recommended; --no-warm-start says otherwise.
    const dtf::core::RecommendedMethod recommended = dtf::core::recommendedMethod();
    QStringList plain = tinyDesign(mission, QString(), dir.filePath(QStringLiteral("plain")));
    plain.removeAt(plain.indexOf(QStringLiteral("--method")) + 1);
    plain.removeAll(QStringLiteral("--method"));
    const Run p = runDtf(plain);
    QVERIFY2(p.exitCode == 0, qPrintable(describe(p)));
    const dtf::core::DesignSettings chosen =
        dtf::core::RunFolder(dir.filePath(QStringLiteral("plain")).toStdString()).settings();
    QCOMPARE(chosen.method, recommended.method);
    QCOMPARE(chosen.warmStart, recommended.warmStart);
    const QString key = QString::fromUtf8(dtf::core::methodKey(recommended.method).data());
    const Run cold = runDtf(tinyDesign(mission, key, dir.filePath(QStringLiteral("cold")))
                            << QStringLiteral("--no-warm-start"));
    QVERIFY2(cold.exitCode == 0, qPrintable(describe(cold)));
    QVERIFY(!dtf::core::RunFolder(dir.filePath(QStringLiteral("cold")).toStdString()).settings().warmStart);
    const Run paper =
        runDtf(tinyDesign(mission, QStringLiteral("2so"), dir.filePath(QStringLiteral("paper"))));
    QVERIFY2(paper.exitCode == 0, qPrintable(describe(paper)));
    QVERIFY(!dtf::core::RunFolder(dir.filePath(QStringLiteral("paper")).toStdString()).settings().warmStart);
    QDir().mkpath(dir.filePath(QStringLiteral("missions/baseline")));
    writeShortDE(dir.filePath(QStringLiteral("missions/DE.json")));
    for (const char* label : {"D", "E"}) {
        QFile::copy(QStringLiteral(DTF_MISSIONS_DIR "/baseline/%1.json").arg(QLatin1String(label)),
                    dir.filePath(QStringLiteral("missions/baseline/%1.json").arg(QLatin1String(label))));
    }
    const QString experiment = dir.filePath(QStringLiteral("experiment"));
    const Run d = runDtf({QStringLiteral("experiment"), QStringLiteral("--protocol"), QStringLiteral("smoke"),
                          QStringLiteral("--missions"), QStringLiteral("DE"), QStringLiteral("--methods"),
                          QStringLiteral("mo,manual"), QStringLiteral("--missions-dir"),
                          dir.filePath(QStringLiteral("missions")), QStringLiteral("--out"), experiment,
                          QStringLiteral("--warm-start"), QStringLiteral("--quiet")});
    QVERIFY2(d.exitCode == 0, qPrintable(describe(d)));
    const auto settings = [&](const char* method) {
        return dtf::core::RunFolder(
                   (experiment + QStringLiteral("/runs/DE/%1/design-1").arg(QLatin1String(method)))
                       .toStdString())
            .settings();
    };
    QVERIFY(settings("mo").warmStart);
    QVERIFY(!settings("manual").warmStart);
    QVERIFY(jsonObject(experiment + QStringLiteral("/protocol.json"))
                .value(QStringLiteral("warmStart"))
                .toBool());
}

namespace {
/// A folder of missions holding a short DE, and the arguments of a small experiment on it with two designs
/// open at once: DTF-MO and DTF-2SO, one design each.
QStringList twoDesignExperiment(const QTemporaryDir& dir, const QString& out) {
    QDir().mkpath(dir.filePath(QStringLiteral("missions")));
    writeShortDE(dir.filePath(QStringLiteral("missions/DE.json")));
    return {QStringLiteral("experiment"),
            QStringLiteral("--protocol"),
            QStringLiteral("smoke"),
            QStringLiteral("--missions"),
            QStringLiteral("DE"),
            QStringLiteral("--methods"),
            QStringLiteral("mo,2so"),
            QStringLiteral("--designs"),
            QStringLiteral("1"),
            QStringLiteral("--budget"),
            QStringLiteral("200"),
            QStringLiteral("--threads"),
            QStringLiteral("2"),
            QStringLiteral("--max-designs"),
            QStringLiteral("2"),
            QStringLiteral("--missions-dir"),
            dir.filePath(QStringLiteral("missions")),
            QStringLiteral("--quiet"),
            QStringLiteral("--out"),
            out};
}

const char* const kTwoDesigns[] = {"/runs/DE/mo/design-1", "/runs/DE/2so/design-1"};
} // namespace

void TestCli::experimentKilledWithTwoDesignsInFlightResumes() {
    QTemporaryDir dir;
    const QString whole = dir.filePath(QStringLiteral("whole")), cut = dir.filePath(QStringLiteral("cut"));
    const Run a = runDtf(twoDesignExperiment(dir, whole));
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    QVERIFY2(a.out.contains(QStringLiteral("# slots busy ")) && a.out.contains(QStringLiteral("CPU / wall")),
             qPrintable(a.out));
    QProcess p;
    p.setProgram(QStringLiteral(DTF_EXECUTABLE));
    p.setArguments(twoDesignExperiment(dir, cut));
    p.start();
    QVERIFY(p.waitForStarted());
    // Killed once both designs are racing.
    const auto racing = [&cut](const char* design) {
        return readAll(cut + QLatin1String(design) + QStringLiteral("/races/loop-1-iteration-1.jsonl"))
                   .count(QLatin1Char('\n')) >= 2;
    };
    for (int i = 0; i < 6000 && !(racing(kTwoDesigns[0]) && racing(kTwoDesigns[1])); ++i) {
        QTest::qWait(10);
    }
    p.kill(); // SIGKILL
    p.waitForFinished();
    for (const char* design : kTwoDesigns) {
        QVERIFY2(racing(design), design);
        QVERIFY2(!QFileInfo::exists(cut + QLatin1String(design) + QStringLiteral("/result.json")), design);
    }
    const Run b = runDtf(twoDesignExperiment(dir, cut));
    QVERIFY2(b.exitCode == 0, qPrintable(describe(b)));
    QCOMPARE(readAll(cut + QStringLiteral("/results.csv")), readAll(whole + QStringLiteral("/results.csv")));
    for (const char* design : kTwoDesigns) {
        QCOMPARE(readAll(cut + QLatin1String(design) + QStringLiteral("/result.json")),
                 readAll(whole + QLatin1String(design) + QStringLiteral("/result.json")));
    }
}

void TestCli::figuresGroupByMissionNotName() {
    // Two missions named AB (the bundled one and an edited copy) are two groups with labels of their own;
    // a run folder copied beside its original is the same design, counted once, with a warning naming both.
    QTemporaryDir dir;
    dtf::core::Mission edited = dtf::core::MissionFile::load(mission("AB").toStdString());
    edited.subMissions[0].demonstrations[0].robots[0].x += 0.01;
    const QString editedFile = dir.filePath(QStringLiteral("AB.json"));
    dtf::core::MissionFile::save(edited, editedFile.toStdString());
    const QString runs = dir.filePath(QStringLiteral("runs"));
    for (const auto& [file, name] : {std::pair{mission("AB"), QStringLiteral("bundled")},
                                     std::pair{editedFile, QStringLiteral("edited")}}) {
        const Run d =
            runDtf({QStringLiteral("design"), QStringLiteral("--mission"), file, QStringLiteral("--method"),
                    QStringLiteral("manual"), QStringLiteral("--score-runs"), QStringLiteral("2"),
                    QStringLiteral("--out"), runs + '/' + name, QStringLiteral("--quiet")});
        QVERIFY2(d.exitCode == 0, qPrintable(describe(d)));
    }
    const Run copy =
        runProgram(QStringLiteral("cp"),
                   {QStringLiteral("-r"), runs + QStringLiteral("/bundled"), runs + QStringLiteral("/copy")});
    QCOMPARE(copy.exitCode, 0);
    const QString figures = dir.filePath(QStringLiteral("figures"));
    const Run f =
        runDtf({QStringLiteral("figures"), QStringLiteral("--results"), runs, QStringLiteral("--out"),
                figures, QStringLiteral("--format"), QStringLiteral("png")});
    QVERIFY2(f.exitCode == 0 && f.out.contains(QStringLiteral("(2 designs, 2 missions)")),
             qPrintable(describe(f)));
    QCOMPARE(f.err.count(QStringLiteral("warning:")), 1);
    QVERIFY2(f.err.contains(QStringLiteral("the same design twice")) &&
                 f.err.contains(QStringLiteral("bundled")) && f.err.contains(QStringLiteral("copy")),
             qPrintable(f.err));
    for (const char* name : {"weights-AB.png", "weights-AB-edited-1.png"}) {
        QVERIFY2(QFile::exists(figures + '/' + QLatin1String(name)), name);
    }
    const QString boxes = readAll(figures + QStringLiteral("/l2-boxplot.csv"));
    QVERIFY2(boxes.contains(QStringLiteral("\nAB,manual,1,")) &&
                 boxes.contains(QStringLiteral("\nAB (edited 1),manual,1,")),
             qPrintable(boxes));
}

void TestCli::designsOfEachRacingMethodOnTheExampleMission() {
    // The mission made in the editor (missions/examples/WG.json: four patches, the cue at 40 s on eight
    // blocks, a start disc) passes the check and designs by each racing method, at a budget small enough
    // for the sanitizer build.
    const QString wg = QStringLiteral(DTF_MISSIONS_DIR "/examples/WG.json");
    const Run check = runDtf({QStringLiteral("mission"), QStringLiteral("check"), wg});
    QVERIFY2(check.exitCode == 0 &&
                 check.out.contains(QStringLiteral("a valid mission WG, 120 s, 2 sub-missions")),
             qPrintable(describe(check)));
    QTemporaryDir dir;
    for (const char* method : {"mo", "2so", "2so-seq"}) {
        const QString out = dir.filePath(QString::fromLatin1(method));
        const Run r = runProgram(
            QStringLiteral(DTF_EXECUTABLE),
            {QStringLiteral("design"), QStringLiteral("--mission"), wg, QStringLiteral("--method"),
             QString::fromLatin1(method), QStringLiteral("--iterations"), QStringLiteral("2"),
             QStringLiteral("--budget"), QStringLiteral("100"), QStringLiteral("--race-iterations"),
             QStringLiteral("1"), QStringLiteral("--estimation-runs"), QStringLiteral("2"),
             QStringLiteral("--score-runs"), QStringLiteral("2"), QStringLiteral("--quiet"),
             QStringLiteral("--out"), out},
            {}, 600000);
        QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
        const dtf::core::RunFolder run(out.toStdString());
        QVERIFY(run.state() == dtf::core::RunState::Finished);
        QVERIFY(run.mission().name == "WG" && run.mission().floor.size() == 4);
        QVERIFY(std::isfinite(run.result().score.l2) && run.result().score.l2 > 0.0);
    }
    // The manual baseline has no machines for labels W and G: refused in the words the desktop program
    // disables it with (core::manualBaselineProblem), and nothing is written.
    const QString manual = dir.filePath(QStringLiteral("manual"));
    const Run r =
        runDtf({QStringLiteral("design"), QStringLiteral("--mission"), wg, QStringLiteral("--method"),
                QStringLiteral("manual"), QStringLiteral("--out"), manual});
    QCOMPARE(r.exitCode, 2);
    const std::string problem =
        dtf::core::manualBaselineProblem(dtf::core::MissionFile::load(wg.toStdString()), wg.toStdString());
    QVERIFY2(r.err.trimmed() == QStringLiteral("dtf design: ") + QString::fromStdString(problem),
             qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(manual + QStringLiteral("/settings.json")));
}

void TestCli::experimentSmokeOnOneMission() {
    // The experiment command on a folder of its own missions: one design of each method, results written,
    // a rerun skips everything, a wrong protocol is refused.
    QTemporaryDir dir;
    QDir().mkpath(dir.filePath(QStringLiteral("missions/baseline")));
    writeShortDE(dir.filePath(QStringLiteral("missions/DE.json")));
    for (const char* label : {"D", "E"}) {
        QFile::copy(QStringLiteral(DTF_MISSIONS_DIR "/baseline/") + QLatin1String(label) +
                        QStringLiteral(".json"),
                    dir.filePath(QStringLiteral("missions/baseline/")) + QLatin1String(label) +
                        QStringLiteral(".json"));
    }
    const QString out = dir.filePath(QStringLiteral("experiment"));
    const QStringList args{QStringLiteral("experiment"),
                           QStringLiteral("--protocol"),
                           QStringLiteral("smoke"),
                           QStringLiteral("--missions"),
                           QStringLiteral("DE"),
                           QStringLiteral("--missions-dir"),
                           dir.filePath(QStringLiteral("missions")),
                           QStringLiteral("--out"),
                           out};
    const Run a = runDtf(args);
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    QVERIFY2(a.out.contains(QStringLiteral("3 of 3 designs done")) &&
                 a.out.contains(QStringLiteral("DTF-2SO")),
             qPrintable(a.out));
    const QString csv = readAll(out + QStringLiteral("/results.csv"));
    QVERIFY(csv.startsWith(QStringLiteral("mission,method,design,row,loop,iteration,d1,d2,l2,t1,t2,w1_1,")));
    QCOMPARE(csv.count(QStringLiteral(",final,")), 3);
    // Its figures without a display: every figure in the formats asked, the PNGs of the size asked.
    const QString figures = dir.filePath(QStringLiteral("figures"));
    const Run f =
        runDtf({QStringLiteral("figures"), QStringLiteral("--results"), out, QStringLiteral("--out"), figures,
                QStringLiteral("--format"), QStringLiteral("png,svg"), QStringLiteral("--png-size"),
                QStringLiteral("800x600")});
    QVERIFY2(f.exitCode == 0 && f.out.contains(QStringLiteral("wrote 12 files")), qPrintable(describe(f)));
    for (const char* name : {"l2-boxplot", "weights-DE", "scatter-DE", "convergence-DE"}) {
        QFile png(figures + '/' + QLatin1String(name) + QStringLiteral(".png"));
        QVERIFY2(png.open(QIODevice::ReadOnly), name);
        const QByteArray head = png.read(24); // signature, then IHDR: width and height, big-endian
        QVERIFY(head.startsWith("\x89PNG\r\n\x1a\n"));
        const auto be = [&head](int at) {
            return (uchar(head[at]) << 24) | (uchar(head[at + 1]) << 16) | (uchar(head[at + 2]) << 8) |
                   uchar(head[at + 3]);
        };
        QCOMPARE(be(16), 800u);
        QCOMPARE(be(20), 600u);
        QVERIFY(readAll(figures + '/' + QLatin1String(name) + QStringLiteral(".svg"))
                    .contains(QStringLiteral("<svg")));
        QVERIFY(QFile::exists(figures + '/' + QLatin1String(name) + QStringLiteral(".csv")));
        QVERIFY(!QFile::exists(figures + '/' + QLatin1String(name) + QStringLiteral(".pdf")));
    }
    const Run g =
        runDtf({QStringLiteral("figures"), QStringLiteral("--results"), out, QStringLiteral("--out"), figures,
                QStringLiteral("--format"), QStringLiteral("gif")});
    QCOMPARE(g.exitCode, 2);
    QVERIFY2(g.err.contains(QStringLiteral("unknown figure format 'gif'")), qPrintable(g.err));
    const Run h = runDtf({QStringLiteral("figures"), QStringLiteral("--results"),
                          dir.filePath(QStringLiteral("none")), QStringLiteral("--out"), figures});
    QCOMPARE(h.exitCode, 2);
    QVERIFY2(h.err.contains(QStringLiteral("none: no such folder or file")), qPrintable(h.err));

    const Run b = runDtf(args);
    QVERIFY2(b.exitCode == 0 && !b.err.contains(QStringLiteral("# design")), qPrintable(describe(b)));
    QCOMPARE(readAll(out + QStringLiteral("/results.csv")), csv);
    // --report prints the same tables and runs nothing; the cost table names every method's designs.
    QVERIFY2(a.out.contains(QRegularExpression(QStringLiteral("\\nDTF-MO +1 +\\d+ "))), qPrintable(a.out));
    const Run report = runDtf(QStringList(args) << QStringLiteral("--report"));
    QVERIFY2(report.exitCode == 0 && report.err.isEmpty(), qPrintable(describe(report)));
    const QString table = a.out.left(a.out.lastIndexOf(QStringLiteral("# 3 of 3")));
    QVERIFY2(!table.isEmpty() && report.out.startsWith(table) &&
                 report.out.contains(QStringLiteral("# 3 of 3 designs done")),
             qPrintable(report.out + "\n---\n" + a.out));
    // --report writes nothing: not into the experiment, and no folder where there is none.
    const QString none = dir.filePath(QStringLiteral("no-experiment"));
    QStringList reportNone = args;
    reportNone.replace(reportNone.indexOf(out), none);
    const Run r0 = runDtf(reportNone << QStringLiteral("--report"));
    QVERIFY2(r0.exitCode == 0 && r0.out.contains(QStringLiteral("# 0 of 3 designs done")),
             qPrintable(describe(r0)));
    QVERIFY(!QFileInfo::exists(none));
    // Asked for a mission the folder has no designs of, --report counts this command's designs apart from
    // the folder's others, which its tables still show.
    QVERIFY(QFile::copy(dir.filePath(QStringLiteral("missions/DE.json")),
                        dir.filePath(QStringLiteral("missions/XX.json"))));
    QStringList other = args;
    other.replace(other.indexOf(QStringLiteral("DE")), QStringLiteral("XX"));
    const Run r1 = runDtf(other << QStringLiteral("--report"));
    QVERIFY2(r1.exitCode == 0 &&
                 r1.out.contains(QStringLiteral(
                     "# 0 of 3 designs done (and 3 other finished designs in the folder, in the tables)")),
             qPrintable(describe(r1)));
    // Its finished designs kept without their race logs (--archive) and put back into a new folder
    // (--restore) are the same experiment: nothing left to run, the same results and tables. The missions
    // folder given as the repository's scripts give it keeps this machine's folders out of the archive.
    const QString archive = dir.filePath(QStringLiteral("archive"));
    const QString restored = dir.filePath(QStringLiteral("restored"));
    const Run save =
        runDtf({QStringLiteral("experiment"), QStringLiteral("--out"), out, QStringLiteral("--archive"),
                archive, QStringLiteral("--missions-dir"), dir.filePath(QStringLiteral("missions"))});
    QVERIFY2(save.exitCode == 0 && save.err.contains(QStringLiteral("kept 3 more finished designs")),
             qPrintable(describe(save)));
    QVERIFY(!QFileInfo::exists(archive + QStringLiteral("/runs/DE/mo/design-1/races")));
    QVERIFY(QFileInfo::exists(archive + QStringLiteral("/runs/DE/mo/design-1/cost.json")));
    QVERIFY(QFileInfo::exists(archive + QStringLiteral("/runs/DE/mo/design-1/mission.json")));
    // Saving again adds nothing.
    const Run resave = runDtf(
        {QStringLiteral("experiment"), QStringLiteral("--out"), out, QStringLiteral("--archive"), archive});
    QVERIFY2(resave.exitCode == 0 && resave.err.contains(QStringLiteral("kept 0 more")),
             qPrintable(describe(resave)));
    // A kept design opens as it is: its score again on its own seeds.
    const Run scored = runDtf({QStringLiteral("evaluate"), QStringLiteral("--run"),
                               archive + QStringLiteral("/runs/DE/2so/design-1"), QStringLiteral("--json")});
    QVERIFY2(scored.exitCode == 0, qPrintable(describe(scored)));
    const QJsonObject scoredJson = QJsonDocument::fromJson(scored.out.toUtf8()).object();
    QCOMPARE(scoredJson.value(QStringLiteral("L2")).toDouble(),
             scoredJson.value(QStringLiteral("recorded")).toObject().value(QStringLiteral("L2")).toDouble());
    const Run back = runDtf({QStringLiteral("experiment"), QStringLiteral("--out"), restored,
                             QStringLiteral("--restore"), archive});
    QVERIFY2(back.exitCode == 0 && back.err.contains(QStringLiteral("restored 3 finished designs")),
             qPrintable(describe(back)));
    QStringList again = args;
    again.replace(again.indexOf(out), restored);
    const Run e = runDtf(again);
    QVERIFY2(e.exitCode == 0 && !e.err.contains(QStringLiteral("# design")), qPrintable(describe(e)));
    QCOMPARE(readAll(restored + QStringLiteral("/results.csv")), csv);
    QCOMPARE(runDtf(again << QStringLiteral("--report")).out, report.out);

    const Run c =
        runDtf({QStringLiteral("experiment"), QStringLiteral("--protocol"), QStringLiteral("quick"),
                QStringLiteral("--missions"), QStringLiteral("DE"), QStringLiteral("--missions-dir"),
                dir.filePath(QStringLiteral("missions")), QStringLiteral("--out"), out});
    QCOMPARE(c.exitCode, 2);
    QVERIFY2(c.err.contains(QStringLiteral("other settings")), qPrintable(c.err));
    const Run d = runDtf({QStringLiteral("experiment"), QStringLiteral("--protocol"), QStringLiteral("huge"),
                          QStringLiteral("--out"), dir.filePath(QStringLiteral("x"))});
    QCOMPARE(d.exitCode, 2);
    QVERIFY2(d.err.contains(QStringLiteral("unknown protocol \"huge\"")), qPrintable(d.err));
    // A method whose race does not fit the protocol's budget is refused before anything is written.
    const QString refused = dir.filePath(QStringLiteral("refused"));
    const Run r =
        runDtf({QStringLiteral("experiment"), QStringLiteral("--protocol"), QStringLiteral("smoke"),
                QStringLiteral("--methods"), QStringLiteral("mo,mo-rank"), QStringLiteral("--missions"),
                QStringLiteral("DE"), QStringLiteral("--missions-dir"),
                dir.filePath(QStringLiteral("missions")), QStringLiteral("--out"), refused});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(QStringLiteral("mo-rank on DE")) &&
                 r.err.contains(QStringLiteral("below one race")),
             qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(refused));
}

#ifdef DTF_MPIRUN
namespace {
/// `mpirun -np N --oversubscribe program ...`. These machines and CI run as root, which OpenMPI refuses
/// unless both of these say it is meant; --oversubscribe lets 3 ranks share 2 cores.
QProcess* startMpiProgram(const QString& program, int ranks, const QStringList& arguments) {
    auto* p = new QProcess;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("OMPI_ALLOW_RUN_AS_ROOT"), QStringLiteral("1"));
    env.insert(QStringLiteral("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"), QStringLiteral("1"));
    // Under the sanitizers, no leak check in the MPI ranks: OpenMPI keeps allocations past MPI_Finalize
    // in plug-ins it unloads, which LeakSanitizer can then not tell from ours. The same design code is
    // leak-checked by every test that runs it without MPI.
    env.insert(QStringLiteral("ASAN_OPTIONS"), QStringLiteral("detect_leaks=0:abort_on_error=1"));
    p->setProcessEnvironment(env);
    p->setProgram(QStringLiteral(DTF_MPIRUN));
    p->setArguments(QStringList{QStringLiteral("-np"), QString::number(ranks),
                                QStringLiteral("--oversubscribe"), program} +
                    arguments);
    p->start();
    return p;
}

/// `mpirun -np N --oversubscribe dtf ...`.
QProcess* startMpi(int ranks, const QStringList& arguments) {
    return startMpiProgram(QStringLiteral(DTF_EXECUTABLE), ranks, arguments);
}

/// The pid of MPI rank `rank` among the children of mpirun (they carry OMPI_COMM_WORLD_RANK).
qint64 rankPid(qint64 mpirun, int rank) {
    const QString wanted = QStringLiteral("OMPI_COMM_WORLD_RANK=%1").arg(rank);
    for (const QString& entry : QDir(QStringLiteral("/proc")).entryList(QDir::Dirs)) {
        bool number = false;
        const qint64 pid = entry.toLongLong(&number);
        if (!number) {
            continue;
        }
        const QStringList stat = readAll(QStringLiteral("/proc/%1/stat").arg(pid)).split(QLatin1Char(' '));
        if (stat.size() < 4 || stat[3].toLongLong() != mpirun) {
            continue;
        }
        QFile environ(QStringLiteral("/proc/%1/environ").arg(pid));
        if (environ.open(QIODevice::ReadOnly) && environ.readAll().split('\0').contains(wanted.toUtf8())) {
            return pid;
        }
    }
    return -1;
}
} // namespace

void TestCli::mpiDesignIsIdenticalToLocal_data() {
    QTest::addColumn<QString>("method");
    QTest::newRow("DTF-2SO") << QStringLiteral("2so");
    // The second loop's mission has a lead-in: the workers get it with the mission file.
    QTest::newRow("DTF-2SO-seq") << QStringLiteral("2so-seq");
}

void TestCli::mpiDesignIsIdenticalToLocal() {
    QFETCH(QString, method);
    QTemporaryDir dir;
    const QString mission = dir.filePath(QStringLiteral("DE-short.json"));
    writeShortDE(mission);
    const QString local = dir.filePath(QStringLiteral("local")),
                  cluster = dir.filePath(QStringLiteral("mpi"));
    QStringList arguments = tinyDesign(mission, method, local);
    const Run a = runDtf(arguments);
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    arguments.last() = cluster;
    arguments[arguments.indexOf(QStringLiteral("--threads")) + 1] = QStringLiteral("1"); // per worker rank
    std::unique_ptr<QProcess> p(startMpi(3, arguments));
    QVERIFY(p->waitForFinished(120000));
    QVERIFY2(p->exitCode() == 0, p->readAllStandardError().constData());
    QCOMPARE(readAll(cluster + QStringLiteral("/result.json")),
             readAll(local + QStringLiteral("/result.json")));
    QCOMPARE(readAll(cluster + QStringLiteral("/iterations.jsonl")),
             readAll(local + QStringLiteral("/iterations.jsonl")));
}

void TestCli::mpiWorkerKilledStopsTheRunAndItResumes() {
    QTemporaryDir dir;
    const QString mission = dir.filePath(QStringLiteral("DE-short.json"));
    writeShortDE(mission);
    const QString whole = dir.filePath(QStringLiteral("whole")), cut = dir.filePath(QStringLiteral("cut"));
    const Run a = runDtf(tinyDesign(mission, QStringLiteral("mo"), whole));
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    QStringList arguments = tinyDesign(mission, QStringLiteral("mo"), cut);
    arguments[arguments.indexOf(QStringLiteral("--threads")) + 1] = QStringLiteral("1");
    std::unique_ptr<QProcess> p(startMpi(3, arguments));
    QVERIFY(p->waitForStarted());
    const QString race = cut + QStringLiteral("/races/loop-1-iteration-2.jsonl");
    for (int i = 0; i < 6000 && readAll(race).count(QLatin1Char('\n')) < 12; ++i) {
        QTest::qWait(10);
    }
    const qint64 worker = rankPid(p->processId(), 1);
    QVERIFY(worker > 0);
    QVERIFY(::kill(static_cast<pid_t>(worker), SIGKILL) == 0);
    QVERIFY(p->waitForFinished(60000));
    QVERIFY(p->exitCode() != 0);
    const QString err = QString::fromUtf8(p->readAllStandardError());
    QVERIFY2(err.contains(QStringLiteral("rank 1")), qPrintable(err));
    QVERIFY(!QFileInfo::exists(cut + QStringLiteral("/result.json")));
    const Run b = runDtf({QStringLiteral("design"), QStringLiteral("--resume"), cut});
    QVERIFY2(b.exitCode == 0, qPrintable(describe(b)));
    QCOMPARE(readAll(cut + QStringLiteral("/result.json")), readAll(whole + QStringLiteral("/result.json")));
}
void TestCli::mpiPoolRefusesWorkAfterAnError() {
    // A worker rank fails on a batch; the pool then refuses the next batch instead of running it (chunks
    // of the failed one could still be out, and their results land in the next one's place).
    QTemporaryDir dir;
    const QString mission = dir.filePath(QStringLiteral("DE-short.json"));
    writeShortDE(mission);
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("OMPI_ALLOW_RUN_AS_ROOT"), QStringLiteral("1"));
    env.insert(QStringLiteral("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"), QStringLiteral("1"));
    env.insert(QStringLiteral("ASAN_OPTIONS"), QStringLiteral("detect_leaks=0:abort_on_error=1"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(DTF_MPIRUN),
            {QStringLiteral("-np"), QStringLiteral("2"), QStringLiteral("--oversubscribe"),
             QStringLiteral(DTF_MPI_POOL_HELPER), mission});
    QVERIFY(p.waitForFinished(60000));
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    QVERIFY2(p.exitCode() == 0, qPrintable(out + QString::fromUtf8(p.readAllStandardError())));
    QVERIFY2(out.contains(QStringLiteral("first batch: MPI rank 1: simulation job for unknown mission")),
             qPrintable(out));
    QVERIFY2(
        out.contains(QStringLiteral("second batch: the MPI pool takes no more work after an earlier error")),
        qPrintable(out));
}

void TestCli::mpiRankOfAnotherBuildIsRefused() {
    // The wire's version is checked at the greeting, both ways: a worker of another build is refused by
    // rank 0, and rank 0 of another build by the workers, with one line that names both builds.
    const QString same = QStringLiteral("run the same build of dtf on every rank");
    const QString newer =
        QStringLiteral("dtf-mpi version %1 (dtf 9.9.9)").arg(dtf::core::MpiMessage::kVersion + 1);
    std::unique_ptr<QProcess> worker(
        startMpiProgram(QStringLiteral(DTF_MPI_OTHER_BUILD), 2, {QStringLiteral("foreign-worker")}));
    QVERIFY(worker->waitForFinished(60000));
    QString out = QString::fromUtf8(worker->readAllStandardOutput());
    QVERIFY2(worker->exitCode() == 0, qPrintable(out + QString::fromUtf8(worker->readAllStandardError())));
    QVERIFY2(
        out.contains(QStringLiteral("refused: MPI rank 1 runs another build of dtf: it speaks ") + newer) &&
            out.contains(same),
        qPrintable(out));
    std::unique_ptr<QProcess> rank0(
        startMpiProgram(QStringLiteral(DTF_MPI_OTHER_BUILD), 2, {QStringLiteral("foreign-rank0")}));
    QVERIFY(rank0->waitForFinished(60000));
    out = QString::fromUtf8(rank0->readAllStandardOutput());
    QVERIFY2(rank0->exitCode() == 0, qPrintable(out + QString::fromUtf8(rank0->readAllStandardError())));
    QVERIFY2(
        out.contains(QStringLiteral("rank 1 answered: rank 0 runs another build of dtf: it speaks ") + newer),
        qPrintable(out));
    QVERIFY2(out.contains(QStringLiteral("rank 1 stopped with status 2")), qPrintable(out));
    // `dtf design` as rank 0 with a worker of another build: one line, a failure, no hang.
    QTemporaryDir dir;
    const QString mission = dir.filePath(QStringLiteral("DE-short.json"));
    writeShortDE(mission);
    std::unique_ptr<QProcess> design(
        startMpi(1, tinyDesign(mission, QStringLiteral("mo"), dir.filePath(QStringLiteral("run"))) +
                        QStringList{QStringLiteral(":"), QStringLiteral("-np"), QStringLiteral("1"),
                                    QStringLiteral(DTF_MPI_OTHER_BUILD), QStringLiteral("foreign-worker")}));
    QVERIFY(design->waitForFinished(60000));
    const QString err = QString::fromUtf8(design->readAllStandardError());
    QVERIFY(design->exitCode() != 0);
    QVERIFY2(err.contains(QStringLiteral("dtf: MPI rank 1 runs another build of dtf: it speaks ") + newer),
             qPrintable(err));
}

void TestCli::mpiExperimentIsIdenticalToLocal() {
    // The two designs side by side over 2 worker ranks give the results of the local run.
    QTemporaryDir dir;
    const QString local = dir.filePath(QStringLiteral("local")),
                  cluster = dir.filePath(QStringLiteral("mpi"));
    const Run a = runDtf(twoDesignExperiment(dir, local));
    QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
    QStringList arguments = twoDesignExperiment(dir, cluster);
    arguments[arguments.indexOf(QStringLiteral("--threads")) + 1] = QStringLiteral("1"); // per worker rank
    std::unique_ptr<QProcess> p(startMpi(3, arguments));
    QVERIFY(p->waitForFinished(180000));
    QVERIFY2(p->exitCode() == 0, p->readAllStandardError().constData());
    QVERIFY2(p->readAllStandardOutput().contains("# slots busy "), "no slot report");
    QCOMPARE(readAll(cluster + QStringLiteral("/results.csv")),
             readAll(local + QStringLiteral("/results.csv")));
    for (const char* design : kTwoDesigns) {
        QCOMPARE(readAll(cluster + QLatin1String(design) + QStringLiteral("/result.json")),
                 readAll(local + QLatin1String(design) + QStringLiteral("/result.json")));
    }
}
#else
void TestCli::mpiDesignIsIdenticalToLocal_data() {
    QTest::addColumn<QString>("method");
    QTest::newRow("DTF-2SO") << QStringLiteral("2so");
}
void TestCli::mpiDesignIsIdenticalToLocal() {
    QSKIP("built without MPI (OpenMPI and mpirun not found when configuring): the MPI back end is untested");
}
void TestCli::mpiWorkerKilledStopsTheRunAndItResumes() {
    QSKIP("built without MPI (OpenMPI and mpirun not found when configuring): the MPI back end is untested");
}
void TestCli::mpiPoolRefusesWorkAfterAnError() {
    QSKIP("built without MPI (OpenMPI and mpirun not found when configuring): the MPI back end is untested");
}
void TestCli::mpiRankOfAnotherBuildIsRefused() {
    QSKIP("built without MPI (OpenMPI and mpirun not found when configuring): the MPI back end is untested");
}
void TestCli::mpiExperimentIsIdenticalToLocal() {
    QSKIP("built without MPI (OpenMPI and mpirun not found when configuring): the MPI back end is untested");
}
#endif

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"

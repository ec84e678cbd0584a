// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Recordings: a recorded run reads back frame by frame; unwritable paths fail early and leave nothing;
// other format versions, garbage and truncated files are refused with a message naming the file.

#include "SimTestSupport.h"
#include "sim/Recording.h"
#include "sim/Simulation.h"
#include "sim/arena/Arena.h"
#include "sim/control/RandomWalkController.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace dtf::sim;

namespace {

struct Expected {
    int step;
    std::vector<Colour> blocks;
    std::vector<Recording::RobotFrame> robots;
};

Expected snapshot(const Simulation& sim) {
    Expected e{sim.stepsDone(), {sim.blockColours().begin(), sim.blockColours().end()}, {}};
    for (int i = 0; i < sim.robotCount(); ++i) {
        const RobotBody& b = sim.robot(i);
        e.robots.push_back({static_cast<float>(b.position.x), static_cast<float>(b.position.y),
                            static_cast<float>(b.heading), b.led,
                            static_cast<std::uint8_t>(sim.controller(i).stateIndex())});
    }
    return e;
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return f.readAll();
}

bool writeAll(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

/// The unsigned little-endian number of `size` bytes at `at`.
std::uint64_t littleEndian(const QByteArray& bytes, qsizetype at, int size) {
    std::uint64_t v = 0;
    for (int i = size - 1; i >= 0; --i) {
        v = (v << 8) | static_cast<unsigned char>(bytes.at(at + i));
    }
    return v;
}

/// The message of the std::runtime_error that Recording::load throws, or nothing if it loads.
std::optional<std::string> loadError(const QString& path) {
    try {
        (void)Recording::load(path.toStdString());
    } catch (const std::runtime_error& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

} // namespace

class TestRecording : public QObject {
    Q_OBJECT

private slots:
    void init();
    void recordedRunLoadsBack();
    void headerLayout();
    void missingFolderThrowsAndLeavesNothing();
    void unfinishedRecordingLeavesNothing();
    void otherMajorVersionIsRefused();
    void newerMinorVersionIsRead();
    void garbageIsRefused();
    void truncatedFileIsRefused();
    void missingFileIsRefused();

private:
    /// Records `steps` steps of a 20-robot random walk into `path`.
    void record(const QString& path, int steps, std::vector<Expected>* expected = nullptr);

    std::optional<QTemporaryDir> dir_;
};

void TestRecording::init() {
    dir_.emplace();
    QVERIFY(dir_->isValid());
}

void TestRecording::record(const QString& path, int steps, std::vector<Expected>* expected) {
    SimulationSettings settings;
    settings.seed = 77;
    Simulation sim(Arena::paperHexagon(), settings, RandomWalkController::factory());
    RecordingWriter writer(path.toStdString());
    sim.setObserver(&writer); // observes the start
    if (expected != nullptr) {
        expected->push_back(snapshot(sim));
    }
    for (int s = 0; s < steps; ++s) {
        sim.step();
        if (expected != nullptr) {
            expected->push_back(snapshot(sim));
        }
    }
    writer.finish();
}

void TestRecording::recordedRunLoadsBack() {
    // 620 steps: across the red-to-blue switch at 60 s.
    const QString path = dir_->filePath(QStringLiteral("run.rec"));
    std::vector<Expected> expected;
    record(path, 620, &expected);
    QVERIFY(QFile::exists(path));
    QCOMPARE(QDir(dir_->path()).entryList(QDir::Files | QDir::Hidden),
             QStringList{QStringLiteral("run.rec")});

    const Recording r = Recording::load(path.toStdString());
    QCOMPARE(r.robotCount, 20);
    QCOMPARE(r.blockCount, 24);
    QCOMPARE(r.controlStep, 0.1);
    QCOMPARE(r.seed, std::uint64_t{77});
    QCOMPARE(r.frames.size(), std::size_t{621}); // the start and one per step
    bool sawTurning = false;
    for (std::size_t k = 0; k < r.frames.size(); ++k) {
        const Recording::Frame& f = r.frames[k];
        const Expected& e = expected[k];
        QCOMPARE(f.step, static_cast<int>(k));
        QCOMPARE(f.step, e.step);
        QVERIFY(f.blocks == e.blocks);
        QCOMPARE(f.robots.size(), std::size_t{20});
        for (std::size_t i = 0; i < f.robots.size(); ++i) {
            // Exactly the poses as floats.
            QVERIFY(f.robots[i].x == e.robots[i].x);
            QVERIFY(f.robots[i].y == e.robots[i].y);
            QVERIFY(f.robots[i].heading == e.robots[i].heading);
            QCOMPARE(f.robots[i].led, e.robots[i].led);
            QCOMPARE(f.robots[i].state, e.robots[i].state);
            sawTurning = sawTurning || f.robots[i].led == Colour::Cyan;
        }
    }
    // The random walk shows yellow or cyan from the first step on; the start is unlit.
    QCOMPARE(r.frames[0].robots[3].led, Colour::Off);
    QVERIFY(r.frames[1].robots[3].led == Colour::Yellow || r.frames[1].robots[3].led == Colour::Cyan);
    QVERIFY(sawTurning);
    // Wall colours as the sensors saw them during each step: red until the step at 60 s, then blue.
    QCOMPARE(r.frames[600].blocks[5], Colour::Red);  // the step from 59.9 s
    QCOMPARE(r.frames[601].blocks[5], Colour::Blue); // the step from 60.0 s
    QCOMPARE(r.frames[601].blocks[0], Colour::Green);
}

void TestRecording::headerLayout() {
    const QString path = dir_->filePath(QStringLiteral("header.rec"));
    record(path, 3);
    const QByteArray bytes = readAll(path);
    // 40-byte header, then 4 frames of 4 + 24 + 20 x 14 bytes.
    QCOMPARE(bytes.size(), qsizetype(40 + 4 * (4 + 24 + 20 * 14)));
    QCOMPARE(bytes.left(8), QByteArray("DTFREC\r\n"));
    QCOMPARE(littleEndian(bytes, 8, 2), std::uint64_t{1});   // major version
    QCOMPARE(littleEndian(bytes, 10, 2), std::uint64_t{0});  // minor version
    QCOMPARE(littleEndian(bytes, 12, 4), std::uint64_t{40}); // header size
    QCOMPARE(littleEndian(bytes, 16, 4), std::uint64_t{20}); // robots
    QCOMPARE(littleEndian(bytes, 20, 4), std::uint64_t{24}); // blocks
    QCOMPARE(littleEndian(bytes, 32, 8), std::uint64_t{77}); // seed
    QCOMPARE(littleEndian(bytes, 40, 4), std::uint64_t{0});  // step of the first frame
}

void TestRecording::missingFolderThrowsAndLeavesNothing() {
    const QString path = dir_->filePath(QStringLiteral("missing/run.rec"));
    try {
        RecordingWriter writer(path.toStdString());
        QFAIL("RecordingWriter accepted a path in a missing folder");
    } catch (const std::runtime_error& e) {
        QVERIFY2(std::string(e.what()).find(path.toStdString()) != std::string::npos, e.what());
    }
    QVERIFY(QDir(dir_->path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, RecordingWriter("/nonexistent-dtf-folder/x.rec"));
    QVERIFY(!QFile::exists(QStringLiteral("/nonexistent-dtf-folder")));
}

void TestRecording::unfinishedRecordingLeavesNothing() {
    const QString path = dir_->filePath(QStringLiteral("unfinished.rec"));
    {
        SimulationSettings settings;
        Simulation sim(Arena::paperHexagon(), settings, RandomWalkController::factory());
        RecordingWriter writer(path.toStdString());
        sim.setObserver(&writer);
        for (int s = 0; s < 10; ++s) {
            sim.step();
        }
        sim.setObserver(nullptr);
    } // destroyed without finish()
    QVERIFY(!QFile::exists(path));
    QVERIFY(QDir(dir_->path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
}

void TestRecording::otherMajorVersionIsRefused() {
    const QString path = dir_->filePath(QStringLiteral("v2.rec"));
    record(path, 2);
    QByteArray bytes = readAll(path);
    bytes[8] = 2; // major version 2
    bytes[9] = 0;
    QVERIFY(writeAll(path, bytes));
    const auto error = loadError(path);
    QVERIFY(error.has_value());
    QVERIFY2(error->find(path.toStdString()) != std::string::npos, error->c_str());
    QVERIFY2(error->find("version 2") != std::string::npos, error->c_str());
}

void TestRecording::newerMinorVersionIsRead() {
    const QString path = dir_->filePath(QStringLiteral("v1.1.rec"));
    record(path, 2);
    const Recording original = Recording::load(path.toStdString());
    QByteArray bytes = readAll(path);
    bytes[10] = 1; // minor version 1, which appends an 8-byte field to the 40-byte header
    bytes[11] = 0;
    bytes[12] = 48;
    bytes.insert(40, QByteArray(8, '\x7f'));
    QVERIFY(writeAll(path, bytes));
    const Recording newer = Recording::load(path.toStdString());
    QCOMPARE(newer.frames.size(), std::size_t{3});
    QCOMPARE(newer.robotCount, original.robotCount);
    for (std::size_t f = 0; f < newer.frames.size(); ++f) {
        QCOMPARE(newer.frames[f].step, original.frames[f].step);
        QCOMPARE(newer.frames[f].robots[7].x, original.frames[f].robots[7].x);
        QCOMPARE(newer.frames[f].robots[7].heading, original.frames[f].robots[7].heading);
    }
}

void TestRecording::garbageIsRefused() {
    const QString path = dir_->filePath(QStringLiteral("garbage.rec"));
    QVERIFY(writeAll(path, QByteArray("this is not a recording, just some text that is long enough\n")));
    auto error = loadError(path);
    QVERIFY(error.has_value());
    QVERIFY2(error->find(path.toStdString()) != std::string::npos, error->c_str());
    QVERIFY2(error->find("not a DTF recording") != std::string::npos, error->c_str());
    QVERIFY(writeAll(path, QByteArray()));
    QVERIFY(loadError(path).has_value());
    QVERIFY(writeAll(path, QByteArray("DTFREC\r\n")));
    QVERIFY(loadError(path).has_value());
}

void TestRecording::truncatedFileIsRefused() {
    const QString path = dir_->filePath(QStringLiteral("cut.rec"));
    record(path, 5);
    QByteArray bytes = readAll(path);
    bytes.chop(7);
    QVERIFY(writeAll(path, bytes));
    const auto error = loadError(path);
    QVERIFY(error.has_value());
    QVERIFY2(error->find(path.toStdString()) != std::string::npos, error->c_str());
    QVERIFY2(error->find("truncated") != std::string::npos, error->c_str());
}

void TestRecording::missingFileIsRefused() {
    const QString path = dir_->filePath(QStringLiteral("nothing-here.rec"));
    const auto error = loadError(path);
    QVERIFY(error.has_value());
    QVERIFY2(error->find(path.toStdString()) != std::string::npos, error->c_str());
}

QTEST_GUILESS_MAIN(TestRecording)
#include "tst_recording.moc"

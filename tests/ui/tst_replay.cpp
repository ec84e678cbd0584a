// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The replay shows what `dtf simulate` computes for the same seed; it plays, steps and exports; recordings
// open; the controller view draws every state and transition and exports the AutoMoDe string. A click on
// the slider's groove jumps there; an exported frame's caption lies outside the arena; the robots' states
// are named as the diagram names them.

#include "core/control/FsmString.h"
#include "core/design/ManualBaseline.h"
#include "core/mission/MissionFile.h"
#include "ui/controller/ControllerView.h"
#include "ui/controller/StateDiagram.h"
#include "ui/replay/ReplayView.h"

#include <QApplication>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QImage>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

using namespace dtf;

namespace {

const char* kFsm =
    "--nstates 2 --s0 4 --att0 4.56 --cle0 4 --n0 1 --n0x0 0 --c0x0 0 --p0x0 0.27 "
    "--s1 0 --rwm1 33 --cle1 5 --n1 2 --n1x0 0 --c1x0 3 --p1x0 4 --w1x0 10.13 --n1x1 0 --c1x1 5 "
    "--p1x1 0.05";

core::ControllerDescription machine() {
    core::ControllerDescription c;
    c.first = core::parseFsmString(kFsm);
    return c;
}

QString missionPath() {
    return QStringLiteral(DTF_MISSIONS_DIR "/DE.json");
}

/// `dtf simulate --json` with these arguments: the captured poses per step.
std::map<int, std::vector<sim::Vec2>> dtfSimulate(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(DTF_EXECUTABLE),
            QStringList{QStringLiteral("simulate"), QStringLiteral("--json")} + args);
    p.waitForFinished(60000);
    const nlohmann::json j = nlohmann::json::parse(p.readAllStandardOutput().toStdString(), nullptr, false);
    std::map<int, std::vector<sim::Vec2>> out;
    if (j.is_object()) {
        for (const auto& c : j["captures"]) {
            for (const auto& pose : c["poses"]) {
                out[c["step"].get<int>()].push_back({pose[0].get<double>(), pose[1].get<double>()});
            }
        }
    }
    return out;
}

core::ControllerDescription manualBaselineOfDE() {
    const core::Mission de = core::MissionFile::load(missionPath().toStdString());
    return core::manualBaseline(de, core::baselineFolderFor(de, missionPath().toStdString()));
}

/// A pixel of the arena's walls (red, blue or green blocks): strongly coloured.
bool wallColoured(QRgb p) {
    const int hi = std::max({qRed(p), qGreen(p), qBlue(p)}), lo = std::min({qRed(p), qGreen(p), qBlue(p)});
    return hi - lo > 90;
}
/// A pixel of text, the arena's outline or a robot's body: dark grey to black.
bool dark(QRgb p) {
    return std::max({qRed(p), qGreen(p), qBlue(p)}) < 110;
}

} // namespace

class TestReplay : public QObject {
    Q_OBJECT

private slots:
    void replayOfASeedShowsWhatDtfSimulatePrints() {
        QTemporaryDir dir;
        const QString controllerFile = dir.filePath(QStringLiteral("c.json"));
        machine().save(controllerFile.toStdString());
        const auto cli =
            dtfSimulate({QStringLiteral("--mission"), missionPath(), QStringLiteral("--controller"),
                         controllerFile, QStringLiteral("--seed"), QStringLiteral("11")});
        QCOMPARE(cli.size(), std::size_t{2});

        ui::ReplayView view;
        view.resize(900, 800);
        view.show();
        view.setRun(core::MissionFile::load(missionPath().toStdString()), machine(), QStringLiteral("test"));
        view.simulate(11);
        QCOMPARE(view.frameCount(), 1201);
        for (const int step : {600, 1200}) {
            view.setFrame(view.frameAtStep(step));
            QCOMPARE(view.recording().frames[static_cast<std::size_t>(view.frame())].step, step);
            const std::vector<sim::Vec2> shown = view.shownPositions();
            QCOMPARE(shown.size(), std::size_t{20});
            for (std::size_t i = 0; i < 20; ++i) {
                // The recording keeps single precision: within 1e-6 m of the double the command line prints.
                QVERIFY2(std::abs(shown[i].x - cli.at(step)[i].x) < 1e-6 &&
                             std::abs(shown[i].y - cli.at(step)[i].y) < 1e-6,
                         qPrintable(QStringLiteral("step %1 robot %2").arg(step).arg(i)));
            }
            QVERIFY(view.demonstrationsShown()); // the sub-mission's demonstrations, faintly, at its end
        }
        view.setFrame(view.frameAtStep(300));
        QVERIFY(!view.demonstrationsShown());
        // The walls turn blue at 60 s (the green corner stays).
        const auto& before = view.recording().frames[static_cast<std::size_t>(view.frameAtStep(599))].blocks;
        const auto& after = view.recording().frames[static_cast<std::size_t>(view.frameAtStep(601))].blocks;
        QCOMPARE(std::count(before.begin(), before.end(), sim::Colour::Red), 20L);
        QCOMPARE(std::count(after.begin(), after.end(), sim::Colour::Blue), 20L);
    }

    void playsStepsAndExports() {
        ui::ReplayView view;
        view.resize(900, 800);
        view.show();
        view.setRun(core::MissionFile::load(missionPath().toStdString()), machine(), QStringLiteral("test"));
        view.simulate(3);
        view.setTrails(true);
        view.setSpeed(16.0);
        view.play();
        QTest::qWait(500);
        view.pause();
        // 16x for half a second is 80 steps: it moved, and not faster than real time allows (a slow or
        // sanitized machine may manage fewer; how many is not the test's business).
        QVERIFY2(view.frame() > 0 && view.frame() <= 90, qPrintable(QString::number(view.frame())));
        const int at = view.frame();
        QTest::qWait(100);
        QCOMPARE(view.frame(), at);
        view.setFrame(at + 1);
        QCOMPARE(view.frame(), at + 1);
        view.setSpeed(100.0);
        QCOMPARE(view.speed(), 16.0);
        QTemporaryDir dir;
        const QStringList files = view.exportFrames(dir.path(), 300, QSize(400, 360));
        QCOMPARE(files.size(), 5); // steps 0, 300, 600, 900, 1200
        QCOMPARE(QImage(files.last()).size(), QSize(400, 360));
        // the button says Pause while playing and Play again once the replay has stopped
        // by itself at its end.
        auto* button = view.findChild<QPushButton*>(QStringLiteral("playButton"));
        QVERIFY(button != nullptr);
        view.setFrame(view.frameCount() - 20);
        button->click();
        QVERIFY(view.isPlaying());
        QCOMPARE(button->text(), QStringLiteral("Pause"));
        QTRY_VERIFY_WITH_TIMEOUT(!view.isPlaying(), 10000);
        QCOMPARE(view.frame(), view.frameCount() - 1);
        QCOMPARE(button->text(), QStringLiteral("Play"));
    }

    void aClickOnTheSliderJumpsThere() {
        ui::ReplayView view;
        view.resize(900, 800);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setRun(core::MissionFile::load(missionPath().toStdString()), machine(), QStringLiteral("test"));
        view.simulate(2);
        auto* slider = view.findChild<QSlider*>();
        QVERIFY(slider != nullptr);
        QCOMPARE(view.frame(), 0);
        // Three quarters along the groove: about three quarters of the run, not one page further on.
        const QPoint at(slider->width() * 3 / 4, slider->height() / 2);
        QTest::mouseClick(slider, Qt::LeftButton, Qt::NoModifier, at);
        const int expected = (view.frameCount() - 1) * 3 / 4;
        QVERIFY2(std::abs(view.frame() - expected) < view.frameCount() / 20,
                 qPrintable(QStringLiteral("frame %1, expected about %2").arg(view.frame()).arg(expected)));
        QCOMPARE(slider->value(), view.frame());
        // And back near the start.
        QTest::mouseClick(slider, Qt::LeftButton, Qt::NoModifier, QPoint(slider->width() / 10, at.y()));
        QVERIFY2(view.frame() < view.frameCount() / 5, qPrintable(QString::number(view.frame())));
    }

    void anExportedFramesCaptionLiesOutsideTheArena() {
        ui::ReplayView view;
        view.resize(900, 800);
        view.show();
        view.setRun(core::MissionFile::load(missionPath().toStdString()), machine(), QStringLiteral("test"));
        view.simulate(4);
        QTemporaryDir dir;
        // The default size, at which the arena fills the frame's width or height.
        const QStringList files = view.exportFrames(dir.path(), 1000);
        QCOMPARE(files.size(), 2);
        const QImage image = QImage(files.first()).convertToFormat(QImage::Format_RGB32);
        // The top wall: the first row with a wall colour in it.
        int wallTop = -1;
        for (int y = 0; y < image.height() && wallTop < 0; ++y) {
            for (int x = 0; x < image.width(); ++x) {
                if (wallColoured(image.pixel(x, y))) {
                    wallTop = y;
                    break;
                }
            }
        }
        QVERIFY(wallTop >= 0 && wallTop < image.height() / 4);
        // The caption: the rows of dark pixels from the top down, until a row without any. They all lie
        // above the arena, with a clear row between (were the caption over the wall, the first dark rows
        // would run on into the arena's outline and robots).
        const auto rowIsDark = [&image](int y) {
            for (int x = 0; x < image.width(); ++x) {
                if (dark(image.pixel(x, y))) {
                    return true;
                }
            }
            return false;
        };
        int first = 0;
        while (first < image.height() && !rowIsDark(first)) {
            ++first;
        }
        int last = first;
        while (last + 1 < image.height() && rowIsDark(last + 1)) {
            ++last;
        }
        QVERIFY2(
            first < wallTop && last < wallTop && last - first >= 6,
            qPrintable(
                QStringLiteral("caption rows %1-%2, top wall at row %3").arg(first).arg(last).arg(wallTop)));
    }

    void theRobotsStatesAreNamedAsTheDiagramNamesThem() {
        // A switched controller: before the switch every robot is in A:s<k>, after it some are in B:s<k>,
        // names the Controller tab's diagram shows; never the recording's raw 4-7.
        const core::ControllerDescription manual = manualBaselineOfDE();
        QVERIFY(manual.switched());
        ui::ReplayView view;
        view.resize(900, 800);
        view.setRun(core::MissionFile::load(missionPath().toStdString()), manual, QStringLiteral("manual"));
        view.simulate(6);
        ui::ControllerView diagram;
        diagram.setController(manual, QStringLiteral("manual"));
        QStringList boxes;
        for (const QGraphicsItem* i : diagram.findChild<QGraphicsView*>()->scene()->items()) {
            if (const auto* t = qgraphicsitem_cast<const QGraphicsSimpleTextItem*>(i)) {
                boxes << t->text().section('\n', 0, 0);
            }
        }
        view.setFrame(0);
        for (const QString& n : view.shownStateNames()) {
            QVERIFY2(n.startsWith(QStringLiteral("A:s")) && boxes.contains(n), qPrintable(n));
        }
        view.setFrame(view.frameCount() - 1);
        const QStringList last = view.shownStateNames();
        QVERIFY2(last.filter(QRegularExpression(QStringLiteral("^B:s[0-3]$"))).size() > 0,
                 qPrintable(last.join(' ')));
        for (const QString& n : last) {
            QVERIFY2(boxes.contains(n), qPrintable(n + QStringLiteral(" not among ") + boxes.join(' ')));
        }
        // A single machine's states are s<k>.
        view.setRun(core::MissionFile::load(missionPath().toStdString()), machine(), QStringLiteral("one"));
        view.simulate(6);
        view.setFrame(view.frameCount() / 2);
        for (const QString& n : view.shownStateNames()) {
            QVERIFY2(QRegularExpression(QStringLiteral("^s[0-1]$")).match(n).hasMatch(), qPrintable(n));
        }
    }

    void aLongMessageDoesNotMoveTheLayout() {
        // the message line has a fixed room; a long message does not shrink the arena.
        ui::ReplayView view;
        view.resize(900, 800);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        auto* arena = view.findChild<QGraphicsView*>();
        QVERIFY(arena != nullptr);
        QApplication::processEvents();
        const QRect before = arena->geometry();
        const QString far =
            QStringLiteral("/no/such/folder/") + QString(300, QLatin1Char('x')) + QStringLiteral(".dtfrec");
        QVERIFY(!view.openRecording(far));
        QVERIFY(view.message().size() > 200);
        QApplication::processEvents();
        QCOMPARE(arena->geometry(), before);
    }

    void aRecordingFileOpens() {
        QTemporaryDir dir;
        const QString rec = dir.filePath(QStringLiteral("run.dtfrec"));
        QProcess p;
        p.start(QStringLiteral(DTF_EXECUTABLE),
                {QStringLiteral("simulate"), QStringLiteral("--mission"), missionPath(),
                 QStringLiteral("--seed"), QStringLiteral("5"), QStringLiteral("--record"), rec});
        QVERIFY(p.waitForFinished(60000) && p.exitCode() == 0);
        ui::ReplayView view;
        QVERIFY2(view.openRecording(rec), qPrintable(view.message()));
        QCOMPARE(view.frameCount(), 1201);
        QVERIFY(!view.openRecording(dir.filePath(QStringLiteral("missing.dtfrec"))));
        QVERIFY(view.message().contains(QStringLiteral("missing.dtfrec")));
        QCOMPARE(view.frameCount(), 1201); // the one open stays
    }

    void controllerViewDrawsAndExports() {
        ui::ControllerView view;
        view.resize(900, 600);
        view.show();
        const core::ControllerDescription c = machine();
        view.setController(c, QStringLiteral("test"));
        QCOMPARE(ui::StateDiagram::lastStates(), 2);
        QCOMPARE(ui::StateDiagram::lastArrows(), 3); // one from state 0, two from state 1
        QCOMPARE(view.automodeText(), QString::fromStdString(core::formatFsmString(c.first)));
        QCOMPARE(ui::behaviourLabel(c.first.states[0].behaviour),
                 QStringLiteral("attraction\nα = 4.56\nLEDs yellow"));
        QTemporaryDir dir;
        const QStringList files = view.exportTo(dir.filePath(QStringLiteral("design")));
        QCOMPARE(files.size(), 2);
        QVERIFY(core::ControllerDescription::load(files[1].toStdString()).first == c.first);
        QFile txt(files[0]);
        QVERIFY(txt.open(QIODevice::ReadOnly));
        QVERIFY(core::parseFsmString(txt.readAll().trimmed().toStdString()) == c.first);

        // A switched controller: both machines and the switch.
        const core::ControllerDescription manual = manualBaselineOfDE();
        QVERIFY(manual.switched());
        view.setController(manual, QStringLiteral("manual"));
        QCOMPARE(view.automodeText().split('\n').size(), 2);
        QVERIFY(view.diagramItemCount() > 10);
    }
};

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    TestReplay test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_replay.moc"

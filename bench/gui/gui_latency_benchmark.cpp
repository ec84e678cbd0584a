// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf_bench_gui: how responsive the desktop program stays while it designs, the timings that tests only
// bound generously (tests/ui/tst_runpanel). The real window (offscreen unless QT_QPA_PLATFORM says
// otherwise) on mission DE at a tenth of its length:
//   - event-loop stalls: a 5-ms timer on the GUI thread while smoke designs run on every core; how late
//     it fires (median, 95th percentile, worst). Target: worst under 50 ms.
//   - cancel latency: a design is cancelled in its race and the time until the run panel reports it
//     stopped is measured, several times. Target: at most 1 s.
#include "core/design/DesignSettings.h"
#include "core/mission/MissionFile.h"
#include "tests/ShippedMissions.h"
#include "ui/MainWindow.h"
#include "ui/runs/RunPanel.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <thread>
#include <vector>

namespace {

double quantile(std::vector<double> v, double q) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

dtf::core::DesignSettings smoke(long long budget, int raceIterations) {
    dtf::core::DesignSettings s;
    s.method = dtf::core::DesignMethod::Mo;
    s.budget = {2, budget, raceIterations, 2, 2};
    s.seed = 3;
    return s;
}

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio GUI benchmark"));
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("DE.json"));
    dtf::core::MissionFile::save(dtf::test::shortDE(), file.toStdString());
    dtf::ui::MainWindow window(QStringLiteral(DTF_MISSIONS_DIR));
    window.setPrompts(
        [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Yes; },
        [](const QString&, const QString&) {});
    window.resize(1280, 820);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window) || !window.openFile(file)) {
        std::fprintf(stderr, "dtf_bench_gui: cannot open the window\n");
        return 1;
    }
    dtf::ui::RunPanel* panel = window.runPanel();
    panel->setRunsRoot(dir.filePath(QStringLiteral("runs")));
    panel->setThreads(cores);
    window.showTab(1);
    std::printf("# DTF Studio GUI benchmark (%s platform): the run panel while designs run on %d threads\n",
                qPrintable(QGuiApplication::platformName()), cores);

    // 1. Stalls: three smoke designs in a row, a 5-ms timer on the GUI thread throughout.
    std::vector<double> late;
    {
        QElapsedTimer clock;
        clock.start();
        qint64 last = 0;
        QTimer timer;
        timer.setInterval(5);
        timer.setTimerType(Qt::PreciseTimer);
        QObject::connect(&timer, &QTimer::timeout, [&] {
            const qint64 now = clock.nsecsElapsed();
            if (last > 0) {
                late.push_back(std::max(0.0, (now - last) / 1e6 - 5.0));
            }
            last = now;
        });
        QSignalSpy finished(panel, &dtf::ui::RunPanel::runFinished);
        panel->setSettings(smoke(200, 2));
        timer.start();
        for (int i = 0; i < 3; ++i) {
            panel->start();
        }
        if (!QTest::qWaitFor([&] { return finished.count() == 3; }, 600000)) {
            std::fprintf(stderr, "dtf_bench_gui: the designs did not finish\n");
            return 1;
        }
        timer.stop();
    }
    const double worst = late.empty() ? 0.0 : *std::max_element(late.begin(), late.end());
    std::printf(
        "event-loop stall while designing : median %6.2f ms   95%% %6.2f ms   worst %7.2f ms   (%zu ticks)\n",
        quantile(late, 0.5), quantile(late, 0.95), worst, late.size());

    // 2. Cancel latency, five times: a longer design cancelled once its race is under way.
    std::vector<double> cancels;
    panel->setSettings(smoke(800, 3));
    for (int i = 0; i < 5; ++i) {
        QSignalSpy finished(panel, &dtf::ui::RunPanel::runFinished);
        if (panel->start().isEmpty()) {
            std::fprintf(stderr, "dtf_bench_gui: cannot start: %s\n", qPrintable(panel->message()));
            return 1;
        }
        if (!QTest::qWaitFor([&] { return panel->progressText().contains(QStringLiteral("race step")); },
                             120000)) {
            std::fprintf(stderr, "dtf_bench_gui: the design did not reach its race\n");
            return 1;
        }
        QTest::qWait(200 + 100 * i); // somewhere in a race step
        QElapsedTimer clock;
        clock.start();
        panel->cancel();
        if (!QTest::qWaitFor([&] { return finished.count() == 1; }, 60000)) {
            std::fprintf(stderr, "dtf_bench_gui: a cancel did not stop the design\n");
            return 1;
        }
        cancels.push_back(static_cast<double>(clock.elapsed()));
    }
    std::printf("cancel until the panel says stopped: median %6.0f ms   worst %6.0f ms   (%zu cancels)\n",
                quantile(cancels, 0.5), *std::max_element(cancels.begin(), cancels.end()), cancels.size());
    std::printf("target: worst event-loop stall under 50 ms: %s (%.1f ms)\n",
                worst < 50.0 ? "met" : "NOT met", worst);
    const double slowest = *std::max_element(cancels.begin(), cancels.end());
    std::printf("target: cancel within 1 s: %s (%.0f ms)\n", slowest <= 1000.0 ? "met" : "NOT met", slowest);
    return 0;
}

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf-views-screenshots FOLDER RUNS: the pictures of the Controller tab and of two designs compared, at
// 1280x800 and 1600x1000, into FOLDER (docs/). RUNS is the twelve-mission experiment's runs folder
// (bench/results/twelve-missions/runs), read only: the Controller tab of the real window on EA's DTF-2SO
// design 1 (a switched controller) and on AE's DTF-MO design 2 (four states), and CompareView on EA's
// DTF-2SO and DTF-MO designs 1 at 60 s. Run it under Xvfb (xvfb-run -s "-screen 0 1600x1000x24").
// It prints the smallest text of each diagram as the screen shows it.
#include "ui/MainWindow.h"
#include "ui/compare/CompareView.h"
#include "ui/controller/ControllerView.h"
#include "ui/controller/DiagramView.h"

#include <QApplication>
#include <QDir>
#include <QGraphicsSimpleTextItem>
#include <QStandardPaths>
#include <QTest>

#include <cstdio>

namespace {
bool save(QWidget& w, const QString& path) {
    QTest::qWait(500); // let it settle and paint
    const bool ok = w.grab().save(path, "PNG");
    std::fprintf(stderr, ok ? "wrote %s\n" : "cannot write %s\n", qPrintable(path));
    return ok;
}

/// The em of the smallest text in the diagram, in pixels on the screen.
double smallestText(const dtf::ui::ControllerView& v) {
    double smallest = 1e9;
    const dtf::ui::DiagramView* view = v.diagramView();
    for (const QGraphicsItem* i : view->scene()->items()) {
        if (const auto* t = qgraphicsitem_cast<const QGraphicsSimpleTextItem*>(i)) {
            smallest = std::min(smallest, t->font().pointSizeF() * view->logicalDpiY() / 72.0 * view->zoom());
        }
    }
    return smallest;
}
} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true); // no remembered window layout of the user's
    if (argc != 3) {
        std::fprintf(stderr, "usage: dtf-views-screenshots FOLDER RUNS\n");
        return 2;
    }
    const QString out = QString::fromLocal8Bit(argv[1]);
    const QDir runs(QString::fromLocal8Bit(argv[2]));
    QDir().mkpath(out);
    bool ok = true;
    for (const QSize size : {QSize(1280, 800), QSize(1600, 1000)}) {
        const QString suffix = QStringLiteral("-%1x%2.png").arg(size.width()).arg(size.height());
        {
            dtf::ui::MainWindow window(QStringLiteral(DTF_BUNDLED_MISSIONS));
            window.setPrompts(
                [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::No; },
                [](const QString& title, const QString& text) {
                    std::fprintf(stderr, "%s: %s\n", qPrintable(title), qPrintable(text));
                });
            window.resize(size);
            window.show();
            (void)QTest::qWaitForWindowExposed(&window);
            const std::pair<const char*, const char*> shots[] = {
                {"EA/2so/design-1", "controller-switched"}, {"AE/mo/design-2", "controller-four-states"}};
            for (const auto& [run, name] : shots) {
                ok = window.openRunResult(runs.filePath(QLatin1String(run))) && ok;
                window.showTab(3);
                QTest::qWait(300);
                std::fprintf(stderr, "%s at %dx%d: smallest text %.1f px, %s\n", run, size.width(),
                             size.height(), smallestText(*window.controllerView()),
                             window.controllerView()->stacked() ? "stacked" : "side by side");
                ok = save(window, QDir(out).filePath(QLatin1String(name) + suffix)) && ok;
            }
        }
        {
            dtf::ui::CompareView compare;
            compare.setWindowTitle(QStringLiteral("Compare"));
            compare.resize(size);
            compare.show();
            (void)QTest::qWaitForWindowExposed(&compare);
            ok = compare.setRuns(runs.filePath(QStringLiteral("EA/2so/design-1")),
                                 runs.filePath(QStringLiteral("EA/mo/design-1"))) &&
                 ok;
            compare.setTime(60.0);
            ok = save(compare, QDir(out).filePath(QStringLiteral("compare") + suffix)) && ok;
        }
    }
    return ok ? 0 : 1;
}

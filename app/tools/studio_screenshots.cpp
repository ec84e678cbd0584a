// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf-studio-screenshots FOLDER: the maintainer's tool behind docs/*.png (not installed). It opens the real
// window on the bundled mission AB, puts it in a few states a user would, and saves what the screen shows
// (QScreen::grabWindow: the display server's pixels, so run it under Xvfb: scripts/screenshots.sh).
#include "ui/MainWindow.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/DemonstrationEditor.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>

#include <cstdio>

namespace {
bool shoot(QWidget& w, const QString& path) {
    QTest::qWait(600); // let the window settle and paint
    const QRect g = w.frameGeometry();
    const QPixmap shot = w.screen()->grabWindow(0, g.x(), g.y(), g.width(), g.height());
    const bool ok = !shot.isNull() && shot.save(path, "PNG");
    std::fprintf(stderr, ok ? "wrote %s\n" : "cannot write %s\n", qPrintable(path));
    return ok;
}
} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio screenshots"));
    QStandardPaths::setTestModeEnabled(true); // none of the user's settings or recovery files
    QSettings().clear();                      // and the same first start every time
    if (argc != 2) {
        std::fprintf(stderr, "usage: dtf-studio-screenshots FOLDER\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    dtf::ui::MainWindow window(QStringLiteral(DTF_BUNDLED_MISSIONS));
    window.setPrompts(
        [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; },
        [](const QString&, const QString&) {});
    window.resize(1360, 860);
    window.move(0, 0);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window) ||
        !window.openFile(QStringLiteral(DTF_BUNDLED_MISSIONS "/AB.json"))) {
        return 1;
    }
    dtf::ui::DemonstrationEditor* editor = window.editor();
    editor->view()->fitToWindow();
    bool ok = shoot(window, out.filePath(QStringLiteral("editor-AB.png")));

    // Sub-mission B with the walls after 60 s, A's demonstrations faintly, five robots selected and dragged.
    editor->setCurrent(1, 2);
    editor->actions().showGhosts->setChecked(true);
    editor->scene()->setGhostsVisible(true);
    editor->scene()->selectRobots({0, 1, 2, 3, 4});
    editor->scene()->nudgeSelection({0.0, -0.05});
    window.statusBar()->showMessage(QStringLiteral("5 robots selected; moved 5 cm down (Ctrl+Z undoes)"));
    ok = shoot(window, out.filePath(QStringLiteral("editor-AB-sub-mission-B.png"))) && ok;
    return ok ? 0 : 1;
}

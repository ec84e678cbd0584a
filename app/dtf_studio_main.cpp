// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf-studio: the desktop program. Argument parsing only; the window is ui/MainWindow.
#include "core/Version.h"
#include "ui/MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QScreen>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio"));
    QApplication::setApplicationVersion(QString::fromStdString(std::string(dtf::core::programVersion())));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Design robot swarms from demonstrations: the desktop program."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption missions(
        QStringLiteral("missions"),
        QStringLiteral("The missions folder to list (default: the bundled missions)."), QStringLiteral("DIR"),
        QStringLiteral(DTF_BUNDLED_MISSIONS));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QStringLiteral("Show the window, save a screenshot of it to FILE (PNG) after a moment, and quit."),
        QStringLiteral("FILE"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Window size, WIDTHxHEIGHT."),
                                  QStringLiteral("WxH"));
    const QCommandLineOption noRecovery(QStringLiteral("no-recovery"),
                                        QStringLiteral("Do not offer recovery files at start."));
    parser.addOption(missions);
    parser.addOption(screenshot);
    parser.addOption(size);
    parser.addOption(noRecovery);
    parser.addPositionalArgument(QStringLiteral("mission"), QStringLiteral("A mission file to open."),
                                 QStringLiteral("[mission]"));
    parser.process(app);

    dtf::ui::MainWindow window(QDir(parser.value(missions)).absolutePath());
    if (parser.isSet(size)) {
        const QStringList wh = parser.value(size).split('x');
        if (wh.size() != 2 || wh[0].toInt() <= 0 || wh[1].toInt() <= 0) {
            std::fprintf(stderr, "dtf-studio: --size: expected WIDTHxHEIGHT, got '%s'\n",
                         qPrintable(parser.value(size)));
            return 2;
        }
        window.resize(wh[0].toInt(), wh[1].toInt());
    }
    window.show();
    const bool recovered = !parser.isSet(noRecovery) && !parser.isSet(screenshot) && window.offerRecovery();
    if (!recovered) {
        if (!parser.positionalArguments().isEmpty()) {
            window.openFile(parser.positionalArguments().first());
        } else if (!window.restoreLastSession()) {
            window.openFile(QDir(parser.value(missions)).filePath(QStringLiteral("AB.json")));
        }
    }
    if (!parser.isSet(screenshot)) {
        window.offerInterruptedRuns();
    }
    if (parser.isSet(screenshot)) {
        const QString file = parser.value(screenshot);
        QTimer::singleShot(1500, &app, [&] {
            // The screen, as a person at it would see the window (the X server's pixels, not a re-render).
            QScreen* s = window.screen();
            const QPixmap shot =
                s->grabWindow(0, window.frameGeometry().x(), window.frameGeometry().y(),
                              window.frameGeometry().width(), window.frameGeometry().height());
            const bool ok = !shot.isNull() && shot.save(file, "PNG");
            std::fprintf(stderr, ok ? "dtf-studio: wrote %s\n" : "dtf-studio: cannot write %s\n",
                         qPrintable(file));
            app.exit(ok ? 0 : 1);
        });
    }
    return QApplication::exec();
}

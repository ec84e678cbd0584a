// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The program draws the simulator's colours as the simulator defines them.

#include "ui/ColourPalette.h"

#include <QTest>

using dtf::sim::Colour;
using dtf::ui::ColourPalette;

class TestColourPalette : public QObject {
    Q_OBJECT

private slots:
    void ledColoursAreTheSimulatorsTable() {
        QCOMPARE(ColourPalette::led(Colour::Red), QColor(255, 0, 0));
        QCOMPARE(ColourPalette::led(Colour::Green), QColor(0, 255, 0));
        QCOMPARE(ColourPalette::led(Colour::Blue), QColor(0, 0, 255));
        QCOMPARE(ColourPalette::led(Colour::Yellow), QColor(255, 255, 0));
        QCOMPARE(ColourPalette::led(Colour::Magenta), QColor(255, 0, 255));
        QCOMPARE(ColourPalette::led(Colour::Cyan), QColor(0, 255, 255));
    }
    void offIsVisibleDarkGrey() {
        const QColor off = ColourPalette::led(Colour::Off);
        QCOMPARE(off.red(), off.green());
        QVERIFY(off.red() > 0 && off.red() < 128);
    }
    void floorGreys() {
        QCOMPARE(ColourPalette::floor(0.0), QColor(0, 0, 0));
        QCOMPARE(ColourPalette::floor(0.5), QColor(128, 128, 128));
        QCOMPARE(ColourPalette::floor(1.0), QColor(255, 255, 255));
        QCOMPARE(ColourPalette::floor(-3.0), QColor(0, 0, 0)); // clamped
        QCOMPARE(ColourPalette::floor(7.0), QColor(255, 255, 255));
    }
};

QTEST_GUILESS_MAIN(TestColourPalette)
#include "tst_colourpalette.moc"

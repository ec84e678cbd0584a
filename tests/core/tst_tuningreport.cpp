// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// What dtf tune prints, as irace prints it: R's columns of numbers and its tables, the table of
// configurations with the parameters in irace's order, irace's notes.
#include "core/tuning/ConfigurationTable.h"
#include "core/tuning/IraceNote.h"
#include "core/tuning/RTable.h"
#include "core/tuning/TuningSpace.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <sstream>

using namespace dtf::core;

namespace {
// A conditional parameter and one with a dependent bound ahead of what they depend on: irace prints them
// after it.
const char* const kSpace = R"(y    "--y "    r (0, 1)  | algo == "b"
algo "--algo " c (a, b)
k    "--k "    i (0, m)
m    "--m "    i (1, 5)
)";

QString printed(const RTable& t) {
    std::ostringstream out;
    t.print(out);
    return QString::fromStdString(out.str());
}
} // namespace

class TestTuningReport : public QObject {
    Q_OBJECT
private slots:
    void rColumn_data();
    void rColumn();
    void tableAsR();
    void parametersInIraceOrder();
    void configurationTable();
    void note();
};

void TestTuningReport::rColumn_data() {
    QTest::addColumn<QList<double>>("xs");
    QTest::addColumn<QStringList>("column");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    // What R's print gives for c(...), cell by cell.
    QTest::newRow("one number of decimals for all")
        << QList<double>{1.5, 2.25, 3} << QStringList{"1.50", "2.25", "3.00"};
    QTest::newRow("seven significant digits") << QList<double>{0.1234567891} << QStringList{"0.1234568"};
    QTest::newRow("large numbers rounded") << QList<double>{1234567.891} << QStringList{"1234568"};
    QTest::newRow("binary noise dropped") << QList<double>{0.1 + 0.2, 1} << QStringList{"0.3", "1.0"};
    QTest::newRow("negative") << QList<double>{-2.5, 10} << QStringList{"-2.5", "10.0"};
    QTest::newRow("zeros") << QList<double>{0, 0} << QStringList{"0", "0"};
    QTest::newRow("NA and infinities")
        << QList<double>{nan, 1, inf, -inf} << QStringList{"NA", "1", "Inf", "-Inf"};
    // R would write 1e-10; ours never uses scientific notation (docs/iterated-frace.md).
    QTest::newRow("small, without an exponent") << QList<double>{1e-10} << QStringList{"0.0000000001"};
    QTest::newRow("empty") << QList<double>{} << QStringList{};
}

void TestTuningReport::rColumn() {
    QFETCH(QList<double>, xs);
    QFETCH(QStringList, column);
    QStringList got;
    for (const std::string& cell : dtf::core::rColumn(std::vector<double>(xs.begin(), xs.end()))) {
        got.append(QString::fromStdString(cell));
    }
    QCOMPARE(got, column);
}

void TestTuningReport::tableAsR() {
    // R: print(data.frame(x = c(1.3, -4), algo = c("b", "a"), row.names = c("1", "10")))
    RTable t;
    t.rowNames = {"1", "10"};
    t.columnNames = {"x", "algo"};
    t.columns = {dtf::core::rColumn({1.3, -4}), {"b", "a"}};
    QCOMPARE(printed(t), QStringLiteral("      x algo\n"
                                        "1   1.3    b\n"
                                        "10 -4.0    a\n"));
    // A name wider than its cells widens the column; no rows leaves the header.
    RTable wide;
    wide.rowNames = {"1t"};
    wide.columnNames = {"configuration"};
    wide.columns = {{"0.5"}};
    QCOMPARE(printed(wide), QStringLiteral("   configuration\n1t           0.5\n"));
    RTable empty;
    empty.columnNames = {"x"};
    empty.columns = {{}};
    QCOMPARE(printed(empty), QStringLiteral(" x\n"));
}

void TestTuningReport::parametersInIraceOrder() {
    const TuningSpace space = TuningSpace::parse(kSpace, "parameters.txt");
    // algo and m first (depth 0, in file order), then y and k (each after what it depends on).
    QCOMPARE(iraceParameterOrder(space), (std::vector<int>{1, 3, 0, 2}));
}

void TestTuningReport::configurationTable() {
    const TuningSpace space = TuningSpace::parse(kSpace, "parameters.txt");
    const std::vector<Configuration> configurations{
        {Value::of(0.25), Value::of(std::string("b")), Value::of(2.0), Value::of(3.0)},
        {Value::na(), Value::of(std::string("a")), Value::of(0.0), Value::of(1.0)},
        {Value::of(0.5), Value::na(), Value::of(4.0), Value::of(5.0)},
    };
    // Rows in the order asked for; an inactive real is NA, an inactive text <NA>, as R prints them.
    QCOMPARE(printed(dtf::core::configurationTable(space, configurations, {2, 1, 3}, 4)),
             QStringLiteral("  algo m    y k\n"
                            "2    a 1   NA 0\n"
                            "1    b 3 0.25 2\n"
                            "3 <NA> 5 0.50 4\n"));
}

void TestTuningReport::note() {
    QCOMPARE(iraceNote("Finished testing", 1797494400),
             std::string("# 2026-12-17 08:00:00 UTC: Finished testing"));
    const std::string now = iraceNote("x");
    QVERIFY(now.starts_with("# 20") && now.ends_with(" UTC: x"));
    QCOMPARE(now.size(), std::string("# 2026-12-17 08:00:00 UTC: x").size());
}

QTEST_GUILESS_MAIN(TestTuningReport)
#include "tst_tuningreport.moc"

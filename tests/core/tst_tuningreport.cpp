// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// What dtf tune prints, as irace prints it: R's columns of numbers and its tables, the table of
// configurations with the parameters in irace's order, irace's notes, the report of a run (text and JSON).
#include "core/tuning/ConfigurationTable.h"
#include "core/tuning/IraceNote.h"
#include "core/tuning/RTable.h"
#include "core/tuning/TuningReport.h"
#include "core/tuning/TuningSpace.h"

#include <QRegularExpression>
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
/// A run's result made by hand: three configurations, elites 2 then 1, two iterations.
TuningResult result() {
    TuningResult r;
    r.configurations = {
        {Value::of(0.25), Value::of(std::string("b")), Value::of(2.0), Value::of(3.0)},
        {Value::na(), Value::of(std::string("a")), Value::of(0.0), Value::of(1.0)},
        {Value::of(0.5), Value::of(std::string("b")), Value::of(4.0), Value::of(5.0)},
    };
    r.elites = {2, 1};
    r.iterationElites = {{3, 1}, {2, 1}};
    r.used = 120;
    r.iterations = 2;
    return r;
}

/// The time stamps of irace's notes, which change from run to run, as DATE.
QString withoutDates(const std::string& text) {
    static const QRegularExpression stamp(
        QStringLiteral("# \\d{4}-\\d\\d-\\d\\d \\d\\d:\\d\\d:\\d\\d UTC: "));
    return QString::fromStdString(text).replace(stamp, QStringLiteral("# DATE UTC: "));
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
    void reportWithoutTestInstances();
    void reportWithTesting();
    void reportAsJson();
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

void TestTuningReport::reportWithoutTestInstances() {
    const TuningSpace space = TuningSpace::parse(kSpace, "parameters.txt");
    const TuningResult r = result();
    const TuningReport report{.space = space, .result = r, .digits = 4, .seconds = 1.5, .log = "run.log"};
    std::ostringstream out;
    report.print(out);
    // irace's headings of the testing phase come whether or not there are test instances.
    QCOMPARE(
        withoutDates(out.str()),
        QStringLiteral("# 120 experiments in 2 iterations, 1.5 s\n"
                       "# Best configurations (first number is the configuration ID; listed from best to "
                       "worst according to the sum of ranks):\n"
                       "  algo m    y k\n"
                       "2    a 1   NA 0\n"
                       "1    b 3 0.25 2\n"
                       "# Best configurations as commandlines (first number is the configuration ID; same "
                       "order as above):\n"
                       "2  --algo a --k 0 --m 1\n"
                       "1  --y 0.25 --algo b --k 2 --m 3\n"
                       "\n\n# Testing of elite configurations: 1 \n"
                       "# Testing iteration configurations: FALSE \n"
                       "# DATE UTC: No test instances, skip testing\n"));
}

void TestTuningReport::reportWithTesting() {
    const TuningSpace space = TuningSpace::parse(kSpace, "parameters.txt");
    const TuningResult r = result();
    EliteTest test;
    test.configurations = {3, 1};
    test.instanceIds = {"1t", "2t"};
    test.seeds = {11, 12};
    test.costs = {{0.5, 1.25}, {-2.0, 3.0}};
    const TuningReport report{.space = space,
                              .result = r,
                              .digits = 4,
                              .seconds = 2.0,
                              .log = "run.log",
                              .testNbElites = 2,
                              .testIterationElites = true,
                              .hasTestInstances = true,
                              .test = test};
    std::ostringstream out;
    report.print(out);
    const QString text = withoutDates(out.str());
    const qsizetype testing = text.indexOf(QStringLiteral("\n\n# Testing of elite configurations: 2 \n"));
    QVERIFY(testing > 0);
    // The tested configurations, then a row of costs per test instance and a column per configuration.
    QCOMPARE(text.mid(testing),
             QStringLiteral("\n\n# Testing of elite configurations: 2 \n"
                            "# Testing iteration configurations: TRUE \n"
                            "# DATE UTC: Testing configurations (in no particular order): 3 1\n"
                            "  algo m    y k\n"
                            "3    b 5 0.50 4\n"
                            "1    b 3 0.25 2\n"
                            "# DATE UTC: Testing results (column number is configuration ID "
                            "in no particular order):\n"
                            "      3    1\n"
                            "1t  0.5 1.25\n"
                            "2t -2.0 3.00\n"
                            "# DATE UTC: Finished testing\n"));
}

void TestTuningReport::reportAsJson() {
    const TuningSpace space = TuningSpace::parse(kSpace, "parameters.txt");
    const TuningResult r = result();
    TuningReport report{
        .space = space, .result = r, .digits = 4, .seconds = 2.5, .cpuSecondsSelf = 0.25, .log = "run.log"};
    nlohmann::json j = report.json();
    QCOMPARE(j["experiments"].get<long long>(), 120LL);
    QCOMPARE(j["iterations"].get<int>(), 2);
    QCOMPARE(j["seconds"].get<double>(), 2.5);
    QCOMPARE(j["cpuSecondsSelf"].get<double>(), 0.25);
    QCOMPARE(j["log"].get<std::string>(), std::string("run.log"));
    QCOMPARE(j["elites"].size(), std::size_t{2});
    QCOMPARE(j["elites"][0]["id"].get<int>(), 2);
    // Values as irace writes them, inactive ones left out.
    QCOMPARE(j["elites"][0]["values"].dump(), std::string(R"({"algo":"a","k":"0","m":"1"})"));
    QCOMPARE(j["elites"][1]["commandLine"].get<std::string>(), std::string("--y 0.25 --algo b --k 2 --m 3"));
    QVERIFY(!j.contains("testing")); // no testing phase ran
    report.test.configurations = {1};
    report.test.instanceIds = {"1t"};
    report.test.seeds = {7};
    report.test.costs = {{0.5}};
    j = report.json();
    QCOMPARE(j["testing"].dump(),
             std::string(R"({"configurations":[1],"costs":[[0.5]],"instances":["1t"],"seeds":[7]})"));
}

QTEST_GUILESS_MAIN(TestTuningReport)
#include "tst_tuningreport.moc"

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The rest of irace's scenario: every irace 3.5 option honoured or refused, forbidden
// configurations, initial configurations, the testing phase, target runner retries; each malformed file
// named by file, line and column.
#include "core/tuning/EliteTesting.h"
#include "core/tuning/ForbiddenConfigurations.h"
#include "core/tuning/InitialConfigurations.h"
#include "core/tuning/IteratedRace.h"
#include "core/tuning/ScenarioFile.h"
#include "core/tuning/ScenarioOptions.h"
#include "core/tuning/TargetRunner.h"
#include "core/tuning/TuningSpace.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sys/stat.h>
#include <tuple>

using namespace dtf::core;

namespace {
// The space of the examples: the optimum is x = 1.3, n = 7, algo = b, y = 0.2, level = mid.
const char* const kSpace = R"(x     "--x "     r (-5, 5)
n     "--n "     i (0, 20)
algo  "--algo "  c (a, b, c)
y     "--y "     r (0, 1)        | algo == "b"
level "--level " o (low, mid, high)
fixed "--fixed " c (one)
)";

TuningSpace space() {
    return TuningSpace::parse(kSpace, "parameters.txt");
}

double cost(const TuningSpace& s, const Configuration& c, int instance, std::uint64_t seed) {
    const auto at = [&](const char* n) -> const Value& { return c[static_cast<std::size_t>(s.indexOf(n))]; };
    double v = std::pow(at("x").number - 1.3, 2) + std::pow(at("n").number - 7, 2) / 10.0 +
               (at("level").text == "mid" ? 0.0 : 3.0);
    v += at("algo").text == "b" ? 4.0 * std::pow(at("y").number - 0.2, 2) : 2.0;
    dtf::base::RandomGenerator noise(seed * 1000003ULL + static_cast<std::uint64_t>(instance));
    return v + 0.1 * noise.normal() + 0.05 * instance;
}

Scenario scenario(long long budget, std::uint64_t seed) {
    Scenario s;
    s.maxExperiments = budget;
    s.seed = seed;
    return s;
}

void write(const QString& path, const std::string& text) {
    std::ofstream(path.toStdString()) << text;
}

/// A scenario folder with the space, two instances, and the lines `extra` added to a minimal scenario.
struct ScenarioFolder {
    QTemporaryDir dir;
    QString path(const char* name) const { return dir.filePath(QString::fromLatin1(name)); }
    std::string scenario(const std::string& extra) {
        write(path("parameters.txt"), kSpace);
        write(path("instances.txt"), "i1\ni2\n");
        write(path("target-runner"), "#!/bin/sh\necho 1\n");
        write(path("scenario.txt"),
              "parameterFile = \"./parameters.txt\"\ntargetRunner = \"./target-runner\"\n"
              "trainInstancesFile = \"./instances.txt\"\nmaxExperiments = 1000\n" +
                  extra + "\n");
        return path("scenario.txt").toStdString();
    }
};

/// What an honoured option must have changed in the file read.
struct Honoured {
    const char* line;
    std::function<bool(const ScenarioFile&)> took;
};

// One per option of irace 3.5 that dtf honours, set to something other than irace's default.
const std::vector<std::pair<const char*, Honoured>>& honouredOptions() {
    static const std::vector<std::pair<const char*, Honoured>> all{
        {"scenarioFile",
         {"scenarioFile = \"./other.txt\"", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"execDir",
         {"execDir = \"./run\"", [](const ScenarioFile& f) { return f.execDir.ends_with("/run"); }}},
        {"parameterFile",
         {"parameterFile = \"./other-parameters.txt\"",
          [](const ScenarioFile& f) { return f.parameterFile.ends_with("/other-parameters.txt"); }}},
        {"forbiddenFile",
         {"forbiddenFile = \"./forbidden.txt\"",
          [](const ScenarioFile& f) { return f.forbiddenFile.ends_with("/forbidden.txt"); }}},
        {"configurationsFile",
         {"configurationsFile = \"./configurations.txt\"",
          [](const ScenarioFile& f) { return f.configurationsFile.ends_with("/configurations.txt"); }}},
        {"trainInstancesDir",
         {"trainInstancesDir = \"./inst\"",
          [](const ScenarioFile& f) {
              return f.instances.size() == 2 && f.instances[0].ends_with("/inst/i1");
          }}},
        {"trainInstancesFile",
         {"trainInstancesFile = \"./three.txt\"",
          [](const ScenarioFile& f) {
              // irace's default folder, ./Instances, before each line
              return f.instances.size() == 3 && f.instances[2].ends_with("/Instances/i3");
          }}},
        {"sampleInstances",
         {"sampleInstances = FALSE", [](const ScenarioFile& f) { return !f.scenario.sampleInstances; }}},
        {"testInstancesDir",
         {"testInstancesDir = \"./inst\"",
          [](const ScenarioFile& f) { return f.testInstances.size() == 2; }}},
        {"testInstancesFile",
         {"testInstancesFile = \"./instances.txt\"",
          [](const ScenarioFile& f) { return f.testInstances.size() == 2; }}},
        {"testNbElites", {"testNbElites = 3", [](const ScenarioFile& f) { return f.testNbElites == 3; }}},
        {"testIterationElites",
         {"testIterationElites = 1", [](const ScenarioFile& f) { return f.testIterationElites; }}},
        {"testType",
         {"testType = \"friedman\"", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"firstTest", {"firstTest = 6", [](const ScenarioFile& f) { return f.scenario.firstTest == 6; }}},
        {"eachTest", {"eachTest = 2", [](const ScenarioFile& f) { return f.scenario.eachTest == 2; }}},
        {"targetRunner",
         {"targetRunner = \"./other-runner\"",
          [](const ScenarioFile& f) { return f.targetRunner.ends_with("/other-runner"); }}},
        {"targetRunnerLauncherArgs",
         {"targetRunnerLauncherArgs = \"-u {targetRunner} {targetRunnerArgs}\"",
          [](const ScenarioFile& f) { return f.unsupported.empty(); }}}, // only with targetRunnerLauncher
        {"targetRunnerRetries",
         {"targetRunnerRetries = 2", [](const ScenarioFile& f) { return f.targetRunnerRetries == 2; }}},
        {"deterministic",
         {"deterministic = TRUE", [](const ScenarioFile& f) { return f.scenario.deterministic; }}},
        {"maxExperiments",
         {"maxExperiments = 1234", [](const ScenarioFile& f) { return f.scenario.maxExperiments == 1234; }}},
        {"budgetEstimation",
         {"budgetEstimation = 0.05", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"minMeasurableTime",
         {"minMeasurableTime = 0.1", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"parallel", {"parallel = 3", [](const ScenarioFile& f) { return f.scenario.parallel == 3; }}},
        {"digits", {"digits = 2", [](const ScenarioFile& f) { return f.scenario.digits == 2; }}},
        {"quiet", {"quiet = 1", [](const ScenarioFile& f) { return f.quiet; }}},
        {"seed", {"seed = 99", [](const ScenarioFile& f) { return f.scenario.seed == 99; }}},
        {"softRestart", {"softRestart = 0", [](const ScenarioFile& f) { return !f.scenario.softRestart; }}},
        {"softRestartThreshold",
         {"softRestartThreshold = 0.01",
          [](const ScenarioFile& f) { return f.scenario.softRestartThreshold == 0.01; }}},
        {"elitist", {"elitist = 0", [](const ScenarioFile& f) { return !f.scenario.elitist; }}},
        {"elitistNewInstances",
         {"elitistNewInstances = 2",
          [](const ScenarioFile& f) { return f.scenario.elitistNewInstances == 2; }}},
        {"elitistLimit",
         {"elitistLimit = 3", [](const ScenarioFile& f) { return f.scenario.elitistLimit == 3; }}},
        {"cappingType",
         {"cappingType = \"mean\"", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"boundType",
         {"boundType = \"instance\"", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"boundDigits", {"boundDigits = 2", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"boundPar", {"boundPar = 10", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"boundAsTimeout",
         {"boundAsTimeout = 0", [](const ScenarioFile& f) { return f.unsupported.empty(); }}},
        {"nbIterations",
         {"nbIterations = 7", [](const ScenarioFile& f) { return f.scenario.nbIterations == 7; }}},
        {"nbExperimentsPerIteration",
         {"nbExperimentsPerIteration = 300",
          [](const ScenarioFile& f) { return f.scenario.nbExperimentsPerIteration == 300; }}},
        {"minNbSurvival",
         {"minNbSurvival = 3", [](const ScenarioFile& f) { return f.scenario.minNbSurvival == 3; }}},
        {"nbConfigurations",
         {"nbConfigurations = 20", [](const ScenarioFile& f) { return f.scenario.nbConfigurations == 20; }}},
        {"mu", {"mu = 7", [](const ScenarioFile& f) { return f.scenario.mu == 7; }}},
        {"confidence",
         {"confidence = 0.9", [](const ScenarioFile& f) { return f.scenario.confidence == 0.9; }}},
    };
    return all;
}

// One per option of irace 3.5 that dtf refuses, set to something other than irace's default.
const std::vector<std::pair<const char*, const char*>>& refusedOptions() {
    static const std::vector<std::pair<const char*, const char*>> all{
        {"forbiddenExps", "forbiddenExps = \"x > 1\""},
        {"initConfigurations", "initConfigurations = \"x\""},
        {"logFile", "logFile = \"./my.Rdata\""},
        {"recoveryFile", "recoveryFile = \"./irace.Rdata\""},
        {"instances", "instances = \"i1\""},
        {"testInstances", "testInstances = \"i1\""},
        {"testType", "testType = \"t-test\""},
        {"targetRunnerLauncher", "targetRunnerLauncher = \"/usr/bin/python3\""},

        {"targetRunnerData", "targetRunnerData = \"x\""},
        {"targetRunnerParallel", "targetRunnerParallel = \"f\""},
        {"targetEvaluator", "targetEvaluator = \"./target-evaluator\""},
        {"maxTime", "maxTime = 3600"},
        {"loadBalancing", "loadBalancing = FALSE"},
        {"mpi", "mpi = 1"},
        {"batchmode", "batchmode = \"slurm\""},
        {"debugLevel", "debugLevel = 2"},
        {"repairConfiguration", "repairConfiguration = \"f\""},
        {"capping", "capping = TRUE"},
        {"boundMax", "boundMax = 60"},
        {"postselection", "postselection = 0.1"},
        {"aclib", "aclib = TRUE"},
    };
    return all;
}
} // namespace

class TestTuneScenario : public QObject {
    Q_OBJECT
private slots:
    void everyIraceOptionIsHandled();
    void honouredOption_data();
    void honouredOption();
    void refusedOption_data();
    void refusedOption();
    void defaultValuesAreAccepted();
    void unknownOptionsAndBadValues_data();
    void unknownOptionsAndBadValues();
    void closestOption();
    void docsListTheOptionTable();

    void forbiddenExpressions();
    void badForbiddenFiles_data();
    void badForbiddenFiles();
    void initialConfigurations();
    void forbiddenInitialConfigurationsDropped();
    void badConfigurationsFiles_data();
    void badConfigurationsFiles();

    void raceNeverRunsForbiddenConfigurations();
    void initialConfigurationsRaceFirst();
    void nbConfigurationsAndExperimentsPerIteration();
    void testingPhase();
    void targetRunnerRetries();
    void resumeRefusesAnotherRunsLog();
};

void TestTuneScenario::everyIraceOptionIsHandled() {
    // irace 3.5's options (names(defaultScenario()) of Debian's r-cran-irace 3.5): each has a row below.
    const std::vector<std::string> irace{"scenarioFile",
                                         "execDir",
                                         "parameterFile",
                                         "forbiddenExps",
                                         "forbiddenFile",
                                         "initConfigurations",
                                         "configurationsFile",
                                         "logFile",
                                         "recoveryFile",
                                         "instances",
                                         "trainInstancesDir",
                                         "trainInstancesFile",
                                         "sampleInstances",
                                         "testInstancesDir",
                                         "testInstancesFile",
                                         "testInstances",
                                         "testNbElites",
                                         "testIterationElites",
                                         "testType",
                                         "firstTest",
                                         "eachTest",
                                         "targetRunner",
                                         "targetRunnerLauncher",
                                         "targetRunnerLauncherArgs",
                                         "targetRunnerRetries",
                                         "targetRunnerData",
                                         "targetRunnerParallel",
                                         "targetEvaluator",
                                         "deterministic",
                                         "maxExperiments",
                                         "maxTime",
                                         "budgetEstimation",
                                         "minMeasurableTime",
                                         "parallel",
                                         "loadBalancing",
                                         "mpi",
                                         "batchmode",
                                         "digits",
                                         "quiet",
                                         "debugLevel",
                                         "seed",
                                         "softRestart",
                                         "softRestartThreshold",
                                         "elitist",
                                         "elitistNewInstances",
                                         "elitistLimit",
                                         "repairConfiguration",
                                         "capping",
                                         "cappingType",
                                         "boundType",
                                         "boundMax",
                                         "boundDigits",
                                         "boundPar",
                                         "boundAsTimeout",
                                         "postselection",
                                         "aclib",
                                         "nbIterations",
                                         "nbExperimentsPerIteration",
                                         "minNbSurvival",
                                         "nbConfigurations",
                                         "mu",
                                         "confidence"};
    QCOMPARE(irace.size(), std::size_t{62});
    std::vector<std::string> known; // what the reader knows is irace's list, in its order
    for (const ScenarioOption& o : scenarioOptions()) {
        known.emplace_back(o.name);
    }
    QCOMPARE(known, irace);
    // The cases below test each option as its row in the table says.
    std::set<std::string> covered;
    for (const auto& [name, h] : honouredOptions()) {
        covered.insert(name);
        const OptionStatus status = findScenarioOption(name)->status;
        QVERIFY2(status != OptionStatus::Refused, name);
    }
    for (const auto& [name, line] : refusedOptions()) {
        covered.insert(name);
        const OptionStatus status = findScenarioOption(name)->status;
        QVERIFY2(status == OptionStatus::Refused || status == OptionStatus::InPart, name);
    }
    for (const ScenarioOption& o : scenarioOptions()) {
        QVERIFY2(!o.reason.empty(), std::string(o.name).c_str()); // every row says why
    }
    for (const std::string& name : irace) {
        QVERIFY2(covered.count(name) == 1, name.c_str());
    }
    QCOMPARE(covered.size(), irace.size());
}

void TestTuneScenario::honouredOption_data() {
    QTest::addColumn<int>("index");
    for (std::size_t k = 0; k < honouredOptions().size(); ++k) {
        QTest::newRow(honouredOptions()[k].first) << static_cast<int>(k);
    }
}

void TestTuneScenario::honouredOption() {
    QFETCH(int, index);
    const auto& [name, h] = honouredOptions()[static_cast<std::size_t>(index)];
    ScenarioFolder f;
    QVERIFY(QDir().mkpath(f.path("inst")));
    write(f.path("inst/i1"), "1");
    write(f.path("inst/i2"), "2");
    write(f.path("three.txt"), "i1\ni2\ni3\n");
    const ScenarioFile s = ScenarioFile::load(f.scenario(h.line));
    QVERIFY2(s.unsupported.empty(), s.unsupported.empty() ? "" : s.describe(s.unsupported[0]).c_str());
    QVERIFY2(h.took(s), h.line);
}

void TestTuneScenario::refusedOption_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("line");
    for (const auto& [name, line] : refusedOptions()) {
        QTest::newRow(name) << QString::fromLatin1(name) << QString::fromLatin1(line);
    }
}

void TestTuneScenario::refusedOption() {
    QFETCH(QString, name);
    QFETCH(QString, line);
    ScenarioFolder f;
    const ScenarioFile s = ScenarioFile::load(f.scenario(line.toStdString()));
    QCOMPARE(s.unsupported.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(s.unsupported[0].option), name);
    QCOMPARE(s.unsupported[0].line, 5); // after the four lines of the minimal scenario
    const QString said = QString::fromStdString(s.describe(s.unsupported[0]));
    QVERIFY2(said.contains(QStringLiteral("scenario.txt:5: ") + name + QStringLiteral(" = ")),
             qPrintable(said));
    QVERIFY2(said.contains(QStringLiteral("dtf does not support it (")), qPrintable(said));
}

void TestTuneScenario::defaultValuesAreAccepted() {
    // A scenario that spells out irace's defaults of the refused options runs as one that leaves them out.
    ScenarioFolder f;
    const ScenarioFile s = ScenarioFile::load(f.scenario(
        "logFile = \"./irace.Rdata\"\nrecoveryFile = \"\"\nmaxTime = 0\nloadBalancing = TRUE\nmpi = 0\n"
        "debugLevel = 0\ncapping = FALSE\nboundMax = 0\npostselection = 0\naclib = FALSE\n"
        "targetEvaluator = \"\"\ntargetRunnerLauncherArgs = \"{targetRunner} {targetRunnerArgs}\"\n"
        "seed = NA\ntestType = \"\"\nforbiddenExps = NULL"));
    QVERIFY2(s.unsupported.empty(), s.unsupported.empty() ? "" : s.describe(s.unsupported[0]).c_str());
    QCOMPARE(s.scenario.seed, std::uint64_t{1}); // seed NA: dtf's default, 1
}

void TestTuneScenario::unknownOptionsAndBadValues_data() {
    QTest::addColumn<QString>("line");
    QTest::addColumn<QString>("named");
    QTest::newRow("unknown, close to one")
        << "maxExperiment = 100"
        << "scenario.txt:5: unknown option \"maxExperiment\": irace 3.5 has no "
           "such option (did you mean maxExperiments?)";
    QTest::newRow("unknown") << "colour = \"red\""
                             << "scenario.txt:5: unknown option \"colour\": irace 3.5 has no such option";
    QTest::newRow("not a value") << "digits = four"
                                 << "scenario.txt:5: digits = four: a value is a quoted text, a number";
    QTest::newRow("text for a number") << "digits = \"four\""
                                       << "scenario.txt:5: digits must be a number, not \"four\"";
    QTest::newRow("number for a text") << "forbiddenFile = 3"
                                       << "scenario.txt:5: forbiddenFile must be a quoted text, not 3";
    QTest::newRow("not an integer")
        << "testNbElites = 1.5"
        << "scenario.txt:5: testNbElites must be an integer of at least 0, not 1.5";
    QTest::newRow("not a truth value") << "elitist = 2"
                                       << "scenario.txt:5: elitist must be TRUE or FALSE (1 or 0), not 2";
    QTest::newRow("confidence") << "confidence = 1.5"
                                << "scenario.txt:5: confidence must be between 0 and 1";
    QTest::newRow("no test instances") << "testInstancesFile = \"./none.txt\""
                                       << "scenario.txt:5: testInstancesFile: ";
}

void TestTuneScenario::unknownOptionsAndBadValues() {
    QFETCH(QString, line);
    QFETCH(QString, named);
    ScenarioFolder f;
    try {
        ScenarioFile::load(f.scenario(line.toStdString()));
        QFAIL("accepted");
    } catch (const ScenarioFileError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(named), e.what());
    }
}

void TestTuneScenario::closestOption() {
    QCOMPARE(closestScenarioOption("maxExperiment"), std::string_view("maxExperiments"));
    QCOMPARE(closestScenarioOption("MAXTIME"), std::string_view("maxTime")); // letter case aside
    QCOMPARE(closestScenarioOption("paralel"), std::string_view("parallel"));
    QCOMPARE(closestScenarioOption("colour"), std::string_view()); // nothing within two edits
    QVERIFY(findScenarioOption("maxTime") != nullptr);
    QCOMPARE(findScenarioOption("maxTime")->status, OptionStatus::Refused);
    QVERIFY(findScenarioOption("maxtime") == nullptr); // R's names are case-sensitive
}

void TestTuneScenario::docsListTheOptionTable() {
    // docs/iterated-frace.md, "Scenario options", is scenarioOptions() row for row: what the docs say dtf
    // does with an option is what it does. Cells are compared without their backticks (the docs set names as
    // code).
    QFile f(QStringLiteral(DTF_DOCS_DIR "/iterated-frace.md"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    const qsizetype from = text.indexOf(QStringLiteral("\n## Scenario options\n"));
    QVERIFY(from >= 0);
    const QString section = text.mid(from, text.indexOf(QStringLiteral("\n## "), from + 1) - from);
    QStringList rows;
    for (const QString& line : section.split(QLatin1Char('\n'))) {
        if (line.startsWith(QStringLiteral("| `"))) {
            rows.append(line);
        }
    }
    const auto options = scenarioOptions();
    QCOMPARE(static_cast<std::size_t>(rows.size()), options.size());
    const auto word = [](OptionStatus s) {
        switch (s) {
        case OptionStatus::Honoured:
            return "honoured";
        case OptionStatus::InPart:
            return "in part";
        case OptionStatus::NoEffect:
            return "no effect";
        case OptionStatus::Refused:
            return "refused";
        }
        return "?";
    };
    const auto plain = [](std::string_view s) {
        return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())).remove(QLatin1Char('`'));
    };
    for (std::size_t k = 0; k < options.size(); ++k) {
        const QString row = rows[static_cast<qsizetype>(k)];
        QStringList cells = row.mid(2, row.size() - 4).split(QStringLiteral(" | "));
        QCOMPARE(cells.size(), 4);
        for (QString& c : cells) {
            c = c.trimmed().remove(QLatin1Char('`'));
        }
        const ScenarioOption& o = options[k];
        QCOMPARE(cells[0], plain(o.name));
        QCOMPARE(cells[1], plain(o.iraceDefault));
        QCOMPARE(cells[2], QString::fromLatin1(word(o.status)));
        QCOMPARE(cells[3], plain(o.reason));
    }
}

void TestTuneScenario::forbiddenExpressions() {
    const TuningSpace s = space();
    const ForbiddenConfigurations f = ForbiddenConfigurations::parse(
        "## comment\n(algo == \"b\") & (y > 0.5)\n\nx < -4   # trailing comment\n", "forbidden.txt", s);
    QCOMPARE(f.rules().size(), std::size_t{2});
    QCOMPARE(f.rules()[0].line, 2);
    QCOMPARE(f.rules()[1].line, 4);
    const auto config = [&](double x, const char* algo, double y) {
        Configuration c{Value::of(x),
                        Value::of(5.0),
                        Value::of(std::string(algo)),
                        y < 0 ? Value::na() : Value::of(y),
                        Value::of(std::string("mid")),
                        Value::of(std::string("one"))};
        return c;
    };
    QVERIFY(f.forbids(config(0, "b", 0.7)));
    QCOMPARE(f.forbidding(config(0, "b", 0.7))->line, 2);
    QVERIFY(!f.forbids(config(0, "b", 0.3)));
    QCOMPARE(f.forbidding(config(-4.5, "a", -1))->line, 4);
    // y is NA when algo is not b: (algo == "b") is FALSE, and an NA rule forbids nothing, as in irace.
    QVERIFY(!f.forbids(config(0, "a", -1)));
    const ForbiddenConfigurations na = ForbiddenConfigurations::parse("y > 0.5\n", "f.txt", s);
    QVERIFY(!na.forbids(config(0, "a", -1)));
    QVERIFY(na.forbids(config(0, "b", 0.9)));
}

void TestTuneScenario::badForbiddenFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("named");
    QTest::newRow("syntax") << "x > 1\n(x > 1\n"
                            << "forbidden.txt:2: \"(x > 1\": ";
    QTest::newRow("not a parameter") << "\nspeed > 2\n"
                                     << "forbidden.txt:2: \"speed\" in \"speed > 2\" is not a parameter";
    QTest::newRow("dangling operator") << "x > 1 &\n"
                                       << "forbidden.txt:1: \"x > 1 &\": ";
}

void TestTuneScenario::badForbiddenFiles() {
    QFETCH(QString, text);
    QFETCH(QString, named);
    try {
        ForbiddenConfigurations::parse(text.toStdString(), "forbidden.txt", space());
        QFAIL("accepted");
    } catch (const ForbiddenFileError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).startsWith(named), e.what());
    }
    QVERIFY_THROWS_EXCEPTION(ForbiddenFileError,
                             ForbiddenConfigurations::load("/nonexistent/f.txt", space()));
}

void TestTuneScenario::initialConfigurations() {
    const TuningSpace s = space();
    // Columns in any order, texts quoted or not, NA for the inactive, the fixed parameter left out.
    const std::vector<InitialConfiguration> cs = parseInitialConfigurations(
        "# two configurations\nalgo   x     n   y    level\n\"b\"   1.3   7   0.2  mid\na     -2.5  0   NA   "
        "'high'\n",
        "configurations.txt", s);
    QCOMPARE(cs.size(), std::size_t{2});
    QCOMPARE(cs[0].line, 3);
    QCOMPARE(cs[1].line, 4);
    QVERIFY(s.problem(cs[0].configuration).empty());
    QVERIFY(s.problem(cs[1].configuration).empty());
    QCOMPARE(s.commandLine(cs[0].configuration),
             std::string("--x 1.3 --n 7 --algo b --y 0.2 --level mid --fixed one"));
    QCOMPARE(s.commandLine(cs[1].configuration),
             std::string("--x -2.5 --n 0 --algo a --level high --fixed one"));
    QVERIFY(cs[1].configuration[3].isNa());
}

void TestTuneScenario::forbiddenInitialConfigurationsDropped() {
    // As irace: a forbidden row is dropped with a warning (here naming the row and the rule), the others
    // kept in order.
    const TuningSpace s = space();
    const std::vector<InitialConfiguration> cs = parseInitialConfigurations(
        "x n algo y level\n1.3 7 b 0.2 mid\n-4 18 a NA low\n2 3 c NA high\n-4.5 1 c NA mid\n3 1 c NA low\n",
        "configurations.txt", s);
    const ForbiddenConfigurations f =
        ForbiddenConfigurations::parse("# far left\nx < -3\n(algo == \"c\") & (n < 2)\n", "forbidden.txt", s);
    const AllowedConfigurations allowed = dropForbidden(cs, "configurations.txt", f);
    QCOMPARE(allowed.configurations.size(), std::size_t{2});
    QCOMPARE(allowed.configurations[0], cs[0].configuration);
    QCOMPARE(allowed.configurations[1], cs[2].configuration);
    QCOMPARE(allowed.warnings.size(), std::size_t{3});
    QCOMPARE(allowed.warnings[0],
             std::string("configurations.txt:3: the initial configuration is forbidden by "
                         "forbidden.txt:2 (x < -3); dropped"));
    // The first rule that forbids it is named (line 5 breaks both).
    QCOMPARE(allowed.warnings[1],
             std::string("configurations.txt:5: the initial configuration is forbidden by "
                         "forbidden.txt:2 (x < -3); dropped"));
    QCOMPARE(allowed.warnings[2],
             std::string("configurations.txt:6: the initial configuration is forbidden by "
                         "forbidden.txt:3 ((algo == \"c\") & (n < 2)); dropped"));
    // With no forbidden file, nothing is dropped.
    const AllowedConfigurations all = dropForbidden(cs, "configurations.txt", ForbiddenConfigurations());
    QCOMPARE(all.configurations.size(), cs.size());
    QVERIFY(all.warnings.empty());
}

void TestTuneScenario::badConfigurationsFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("named");
    const QString header = QStringLiteral("x n algo y level\n");
    QTest::newRow("not a parameter") << "x n algo y level speed\n1 2 a NA mid 3\n"
                                     << "configurations.txt:1: column 6: \"speed\" is not a parameter";
    QTest::newRow("missing column") << "x n algo level\n1 2 a mid\n"
                                    << "configurations.txt:1: no column for parameter y";
    QTest::newRow("column twice") << "x n algo y level x\n"
                                  << "configurations.txt:1: column 6: parameter x has a column already";
    QTest::newRow("too few values") << header + "1 2 a mid\n"
                                    << "configurations.txt:2: 4 values for the 5 columns of line 1";
    QTest::newRow("not in the domain")
        << header + "1 2 d NA mid\n"
        << "configurations.txt:2: column 3 (algo): \"d\" is not one of a, b, c";
    QTest::newRow("not a number") << header + "one 2 a NA mid\n"
                                  << "configurations.txt:2: column 1 (x): \"one\" is not a number";
    QTest::newRow("not an integer") << header + "1 2.5 a NA mid\n"
                                    << "configurations.txt:2: column 2 (n): 2.5 is not an integer";
    QTest::newRow("out of range") << header + "\n1 2 a NA mid\n7 2 a NA mid\n"
                                  << "configurations.txt:4: column 1 (x): 7 is outside its domain [-5, 5]";
    QTest::newRow("NA while active")
        << header + "1 2 b NA mid\n"
        << "configurations.txt:2: column 4 (y): NA for a parameter that is active";
    QTest::newRow("value while inactive")
        << header + "1 2 a 0.5 mid\n"
        << "configurations.txt:2: column 4 (y): \"0.5\" for a parameter whose "
           "condition (algo == \"b\") is false in this row: it must be NA";
    QTest::newRow("quote not closed") << header + "1 2 \"a NA mid\n"
                                      << "configurations.txt:2: a quote is not closed";
    QTest::newRow("no header") << "# nothing\n"
                               << "configurations.txt: no header";
    QTest::newRow("duplicate") << header + "1 2 a NA mid\n1.0 2 a NA mid\n"
                               << "configurations.txt:3: the same configuration as line 2";
}

void TestTuneScenario::badConfigurationsFiles() {
    QFETCH(QString, text);
    QFETCH(QString, named);
    try {
        parseInitialConfigurations(text.toStdString(), "configurations.txt", space());
        QFAIL("accepted");
    } catch (const ConfigurationsFileError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).startsWith(named), e.what());
    }
}

void TestTuneScenario::raceNeverRunsForbiddenConfigurations() {
    // A third of the space forbidden (algo c) and half of b (y > 0.5): the race samples around both, in the
    // first iteration and from the models later, and never runs one.
    const TuningSpace s = space();
    const ForbiddenConfigurations f =
        ForbiddenConfigurations::parse("algo == \"c\"\n(algo == \"b\") & (y > 0.5)\n", "forbidden.txt", s);
    IteratedRace race(s, scenario(1500, 5), 8);
    race.setForbidden(f);
    int calls = 0;
    const TuningResult r = race.run([&](const Configuration& c, int, int i, std::uint64_t seed) {
        ++calls;
        return f.forbids(c) ? 1e9 : cost(s, c, i, seed);
    });
    QVERIFY(r.iterations >= 3);
    QCOMPARE(static_cast<long long>(calls), r.used);
    for (const Experiment& x : r.experiments) {
        QVERIFY2(!f.forbids(r.configurations[static_cast<std::size_t>(x.configuration - 1)]),
                 qPrintable(QString::fromStdString(
                     s.commandLine(r.configurations[static_cast<std::size_t>(x.configuration - 1)]))));
    }
    for (const Configuration& c : r.configurations) {
        QVERIFY(!f.forbids(c));
    }
    // Without the file the same race does sample such configurations (so the check above means something).
    IteratedRace free(s, scenario(1500, 5), 8);
    const TuningResult all =
        free.run([&](const Configuration& c, int, int i, std::uint64_t seed) { return cost(s, c, i, seed); });
    int forbidden = 0;
    for (const Configuration& c : all.configurations) {
        forbidden += f.forbids(c);
    }
    QVERIFY2(forbidden > 50, qPrintable(QString::number(forbidden)));
    // A file that forbids everything is an error, not a hang.
    IteratedRace none(s, scenario(1500, 5), 8);
    none.setForbidden(ForbiddenConfigurations::parse("x < 10\n", "all.txt", s));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             none.run([](const Configuration&, int, int, std::uint64_t) { return 0.0; }));
}

void TestTuneScenario::initialConfigurationsRaceFirst() {
    const TuningSpace s = space();
    const std::vector<InitialConfiguration> file = parseInitialConfigurations(
        "x n algo y level\n1.3 7 b 0.2 mid\n-3 1 a NA low\n", "configurations.txt", s);
    std::vector<Configuration> initial;
    for (const InitialConfiguration& c : file) {
        initial.push_back(c.configuration);
    }
    IteratedRace race(s, scenario(1200, 2), 8);
    race.setInitialConfigurations(initial);
    const TuningResult r =
        race.run([&](const Configuration& c, int, int i, std::uint64_t seed) { return cost(s, c, i, seed); });
    // Ids 1 and 2, as given, and the very first experiments of the run.
    QCOMPARE(r.configurations[0], initial[0]);
    QCOMPARE(r.configurations[1], initial[1]);
    QCOMPARE(r.experiments[0].configuration, 1);
    QCOMPARE(r.experiments[1].configuration, 2);
    QCOMPARE(r.experiments[0].entry, 0);
    // The optimum, given, survives the first race and stays among the elites to the end.
    QVERIFY(std::find(r.iterationElites.front().begin(), r.iterationElites.front().end(), 1) !=
            r.iterationElites.front().end());
    QVERIFY(std::find(r.elites.begin(), r.elites.end(), 1) != r.elites.end());
    // The first race has as many configurations as without them, irace's N_1 = floor(B_1 / (mu + 1)) =
    // floor(300 / 6) = 50 (B_1 = 1200 / 4 iterations): the file's two and 48 sampled. N_1 is the number
    // alive at the first race's first step; ids 1 to 50 are that race's.
    Scenario one = scenario(1200, 2);
    one.nbIterations = 4; // B_1 as above
    const auto firstRaceOnly = [&](std::vector<Configuration> from) {
        Scenario sc = one;
        IteratedRace first(s, sc, 8);
        first.setInitialConfigurations(std::move(from));
        int raced = 0;
        std::set<int> ids;
        first.onProgress([&](const TuningProgress& p) {
            if (p.iteration == 1) {
                raced = std::max(raced, p.alive);
            }
        });
        const TuningResult t = first.run(
            [&](const Configuration& c, int, int i, std::uint64_t seed) { return cost(s, c, i, seed); });
        for (const Experiment& x : t.experiments) {
            if (x.configuration <= 50) {
                ids.insert(x.configuration);
            }
        }
        return std::pair{raced, ids.size()};
    };
    const auto [withFile, idsWithFile] = firstRaceOnly(initial);
    const auto [without, idsWithout] = firstRaceOnly({});
    QCOMPARE(withFile, 50);
    QCOMPARE(without, 50);
    QCOMPARE(idsWithFile, std::size_t{50});
    QCOMPARE(idsWithout, std::size_t{50});
    // A forbidden or invalid initial configuration is refused.
    IteratedRace forbidden(s, scenario(1200, 2), 8);
    forbidden.setForbidden(ForbiddenConfigurations::parse("x > 1\n", "forbidden.txt", s));
    forbidden.setInitialConfigurations(initial);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, forbidden.run([](const Configuration&, int, int,
                                                                     std::uint64_t) { return 0.0; }));
    Configuration wrong = initial[1];
    wrong[3] = Value::of(0.5); // y set while algo is a
    IteratedRace invalid(s, scenario(1200, 2), 8);
    invalid.setInitialConfigurations({wrong});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             invalid.run([](const Configuration&, int, int, std::uint64_t) { return 0.0; }));
}

void TestTuneScenario::nbConfigurationsAndExperimentsPerIteration() {
    const TuningSpace s = space();
    const auto target = [&](const Configuration& c, int, int i, std::uint64_t seed) {
        return cost(s, c, i, seed);
    };
    const auto configurationsRaced = [](const TuningResult& r) {
        std::set<int> seen;
        for (const Experiment& x : r.experiments) {
            seen.insert(x.configuration);
        }
        return seen.size();
    };
    Scenario few = scenario(2000, 4);
    few.nbConfigurations = 12;
    IteratedRace a(s, few, 8);
    const TuningResult ra = a.run(target);
    // Every race has 12 configurations: 12 in the first, and 12 - elites new ones in each later one.
    std::size_t expected = 12;
    for (std::size_t j = 1; j < ra.iterationElites.size(); ++j) {
        expected += 12 - ra.iterationElites[j - 1].size();
    }
    QCOMPARE(configurationsRaced(ra), expected);
    QVERIFY(ra.iterations >= 5); // small races leave budget for more iterations than the default 4

    Scenario perIteration = scenario(2000, 4);
    perIteration.nbExperimentsPerIteration = 250;
    perIteration.nbIterations = 3;
    IteratedRace b(s, perIteration, 8);
    const TuningResult rb = b.run(target);
    QCOMPARE(rb.iterations, 3);
    QVERIFY2(rb.used <= 3 * 250, qPrintable(QString::number(rb.used)));

    // nbConfigurations above what iteration 1's budget allows: irace skips iterations until one has the
    // budget (here B_j = remaining / (4 - j + 1) grows to 1000 at j = 4: 60 configurations of 6 entries
    // need 360), and that race is the first race, with no elites before it.
    Scenario late = scenario(1000, 4);
    late.nbConfigurations = 60;
    IteratedRace c(s, late, 8);
    const std::vector<InitialConfiguration> file =
        parseInitialConfigurations("x n algo y level\n1.3 7 b 0.2 mid\n", "configurations.txt", s);
    c.setInitialConfigurations({file[0].configuration});
    const TuningResult rc = c.run(target);
    QVERIFY(!rc.elites.empty());
    QCOMPARE(rc.experiments.front().configuration, 1); // the initial one, in the first race run
    std::set<int> firstRace; // ids 1 to 60: the initial one and 59 sampled, all raced
    for (const Experiment& x : rc.experiments) {
        if (x.configuration <= 60) {
            firstRace.insert(x.configuration);
        }
    }
    QCOMPARE(firstRace.size(), std::size_t{60});
    QVERIFY(rc.iterations >= 4); // the iteration index of the last race: 1 to 3 were skipped
    // With a fixed budget per iteration too small for them, no later iteration has more: the run ends at
    // once, without a race (and without spinning through iterations).
    Scenario never = scenario(2000, 4);
    never.nbConfigurations = 60;
    never.nbExperimentsPerIteration = 100;
    IteratedRace d(s, never, 8);
    const TuningResult rd = d.run(target);
    QVERIFY(rd.elites.empty());
    QCOMPARE(rd.used, 0LL);
}

void TestTuneScenario::testingPhase() {
    const TuningSpace s = space();
    IteratedRace race(s, scenario(1200, 3), 8);
    const TuningResult r =
        race.run([&](const Configuration& c, int, int i, std::uint64_t seed) { return cost(s, c, i, seed); });
    QVERIFY(r.iterationElites.size() == static_cast<std::size_t>(r.iterations));
    QCOMPARE(r.iterationElites.back(), r.elites);
    // The final elites, or each iteration's, in iteration order and each once.
    const std::vector<int> two = elitesToTest(r, 2, false);
    QCOMPARE(two, (std::vector<int>{r.elites[0], r.elites[1]}));
    const std::vector<int> perIteration = elitesToTest(r, 1, true);
    std::vector<int> expected;
    for (const std::vector<int>& e : r.iterationElites) {
        if (std::find(expected.begin(), expected.end(), e[0]) == expected.end()) {
            expected.push_back(e[0]);
        }
    }
    QCOMPARE(perIteration, expected);
    QVERIFY(elitesToTest(r, 0, true).empty());
    // Each test instance once per configuration, all configurations with the instance's one seed; the
    // same on any number of threads.
    std::vector<std::tuple<int, int, std::uint64_t>> calls;
    std::mutex m;
    const auto target = [&](const Configuration& c, int id, int i, std::uint64_t seed) {
        const std::lock_guard lock(m);
        calls.emplace_back(id, i, seed);
        return cost(s, c, i, seed);
    };
    const EliteTest one = testElites(two, r, 5, 3, 1, target);
    QCOMPARE(calls.size(), std::size_t{10});
    const EliteTest four = testElites(two, r, 5, 3, 4, target);
    QCOMPARE(one.instanceIds, (std::vector<std::string>{"1t", "2t", "3t", "4t", "5t"}));
    QCOMPARE(one.seeds, four.seeds);
    for (std::size_t i = 0; i < one.seeds.size(); ++i) { // irace's seeds: 1 .. 2^31 - 1, one per instance
        QVERIFY(one.seeds[i] >= 1 && one.seeds[i] <= 2147483647ULL);
        QVERIFY(std::count(one.seeds.begin(), one.seeds.end(), one.seeds[i]) == 1);
    }
    QCOMPARE(one.costs, four.costs);
    QCOMPARE(one.costs.size(), std::size_t{5});
    for (std::size_t i = 0; i < 5; ++i) {
        for (std::size_t c = 0; c < two.size(); ++c) {
            QCOMPARE(one.costs[i][c], cost(s, r.configurations[static_cast<std::size_t>(two[c] - 1)],
                                           static_cast<int>(i), one.seeds[i]));
        }
    }
}

void TestTuneScenario::targetRunnerRetries() {
    // A runner that fails the first two calls (a counter in a file), then prints a cost.
    QTemporaryDir dir;
    const std::string runner = dir.filePath(QStringLiteral("runner.sh")).toStdString();
    write(QString::fromStdString(runner),
          "#!/bin/sh\nn=$(cat count 2>/dev/null || echo 0); n=$((n + 1)); echo $n > count\n"
          "if [ $n -le 2 ]; then echo crashed; exit 3; fi\necho \"$2 0.5\"\n");
    chmod(runner.c_str(), 0755);
    const TuningSpace s = space();
    const Configuration c{Value::of(1.0),
                          Value::of(2.0),
                          Value::of(std::string("a")),
                          Value::na(),
                          Value::of(std::string("mid")),
                          Value::of(std::string("one"))};
    TargetRunner once(runner, dir.path().toStdString(), {"i1"}, s, 4);
    try {
        once(c, 1, 0, 7);
        QFAIL("no retries: the first failure stands");
    } catch (const TargetRunnerError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("exited with status 3")), e.what());
    }
    std::remove((dir.path().toStdString() + "/count").c_str());
    std::vector<std::string> notes;
    TargetRunner retried(runner, dir.path().toStdString(), {"i1"}, s, 4);
    retried.setRetries(2, [&](const std::string& n) { notes.push_back(n); });
    QCOMPARE(retried(c, 1, 0, 7), 1.0); // the third attempt prints "1 0.5": the cost, then a time
    QCOMPARE(notes.size(), std::size_t{2});
    QVERIFY(notes[0].starts_with("Retrying (2 left): target runner exited with status 3"));
    std::remove((dir.path().toStdString() + "/count").c_str());
    TargetRunner short1(runner, dir.path().toStdString(), {"i1"}, s, 4);
    short1.setRetries(1);
    try {
        short1(c, 1, 0, 7);
        QFAIL("one retry is not enough");
    } catch (const TargetRunnerError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("(after 1 retry)")), e.what());
    }
    // Test instances get irace's ids 1t, 2t, ...
    TargetRunner test(runner, dir.path().toStdString(), {"i1", "i2"}, s, 4);
    test.setInstanceIdSuffix("t");
    QCOMPARE(test.arguments(c, 5, 1, 9)[2], std::string("2t"));
}

void TestTuneScenario::resumeRefusesAnotherRunsLog() {
    // A log resumed with another forbidden file (or configurations file, or seed) would give its costs to
    // other configurations: the resumed run stops at the first configuration that differs.
    const TuningSpace s = space();
    const auto target = [&](const Configuration& c, int, int i, std::uint64_t seed) {
        return cost(s, c, i, seed);
    };
    QTemporaryDir dir;
    const std::string log = dir.filePath(QStringLiteral("run.log")).toStdString();
    {
        IteratedRace first(s, scenario(600, 8), 8);
        first.setLog(log);
        first.run(target);
    }
    IteratedRace same(s, scenario(600, 8), 8);
    same.setLog(log);
    const TuningResult again = same.run(target); // the same run: replayed from its log
    QVERIFY(!again.elites.empty());
    IteratedRace other(s, scenario(600, 8), 8);
    other.setLog(log);
    other.setForbidden(ForbiddenConfigurations::parse("algo == \"a\"\n", "forbidden.txt", s));
    try {
        other.run(target);
        QFAIL("resumed another run's log");
    } catch (const std::invalid_argument& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(
                     QStringLiteral("was written by another run: its configuration ")),
                 e.what());
    }
}

QTEST_GUILESS_MAIN(TestTuneScenario)
#include "tst_tunescenario.moc"

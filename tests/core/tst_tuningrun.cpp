// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// A whole dtf tune run without the executable: a scenario on the space of tests/data/tune with a shell target
// runner, what goes to standard output and error, and the exit status.
#include "core/tuning/ExperimentLog.h"
#include "core/tuning/TuningRun.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>
#include <sstream>

using namespace dtf::core;

namespace {
/// What a run printed, and its exit status.
struct Ran {
    int status = -1;
    std::string out;
    std::string err;
};

Ran run(const TuningRun::Options& o) {
    std::ostringstream out, err;
    Ran r;
    r.status = TuningRun(o).run(out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        out.push_back(line);
    }
    return out;
}

/// The space, instances and configurations of tests/data/tune with a target runner and a scenario of its
/// own: the minimal one and the lines `extra`.
struct ScenarioFolder {
    QTemporaryDir dir;
    std::string path(const char* name) const { return dir.filePath(QString::fromLatin1(name)).toStdString(); }
    void write(const char* name, const std::string& text) const { std::ofstream(path(name)) << text; }
    void executable(const char* name, const std::string& text) const {
        write(name, text);
        QFile::setPermissions(dir.filePath(QString::fromLatin1(name)),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    }
    std::string scenario(const std::string& extra) const {
        for (const char* name :
             {"parameters.txt", "instances.txt", "configurations.txt", "test-instances.txt"}) {
            const QString to = dir.filePath(QString::fromLatin1(name));
            if (!QFile::exists(to)) {
                QFile::copy(QStringLiteral(DTF_TESTS_DIR "/data/tune/") + QString::fromLatin1(name), to);
            }
        }
        // A cost from the configuration id and the seed, in the shell alone: one process per experiment
        // keeps the many runs here quick.
        executable("target-runner", "#!/bin/sh\necho $(( ($1 * 7919 + $3) % 1000 ))\n");
        write("scenario.txt", "parameterFile = \"./parameters.txt\"\ntargetRunner = \"./target-runner\"\n"
                              "trainInstancesFile = \"./instances.txt\"\nmaxExperiments = 200\nseed = 3\n" +
                                  extra + "\n");
        return path("scenario.txt");
    }
    TuningRun::Options options(const std::string& extra) const {
        TuningRun::Options o;
        o.scenario = scenario(extra);
        o.log = path("run.log");
        o.quiet = true;
        return o;
    }
};
} // namespace

class TestTuningRun : public QObject {
    Q_OBJECT
private slots:
    void reportsAsIrace();
    void progressOnStandardError();
    void refusesUnsupportedOptions();
    void ignoresUnsupportedOptionsWhenTold();
    void dropsForbiddenInitialConfigurations();
    void existingLogNeedsResume();
    void commandLineOverridesTheScenario();
    void quietScenarioPrintsNothing();
    void badInputIsOneLine_data();
    void badInputIsOneLine();
    void failingTargetRunner();
    void failingTestingPhase();
};

void TestTuningRun::reportsAsIrace() {
    ScenarioFolder f;
    const Ran r = run(f.options(""));
    QCOMPARE(r.status, TuningRun::kDone);
    QVERIFY2(r.err.empty(), r.err.c_str()); // --quiet: no progress
    const std::vector<std::string> out = lines(r.out);
    QVERIFY(out.size() > 8);
    QVERIFY2(out[0].starts_with("# ") && out[0].find(" experiments in ") != std::string::npos,
             out[0].c_str());
    QCOMPARE(out[1],
             std::string("# Best configurations (first number is the configuration ID; listed from best "
                         "to worst according to the sum of ranks):"));
    std::istringstream header(out[2]); // the parameters, the conditional one last
    const std::vector<std::string> names{std::istream_iterator<std::string>(header), {}};
    QCOMPARE(names, (std::vector<std::string>{"x", "n", "algo", "y"}));
    QVERIFY(r.out.find("# Best configurations as commandlines") != std::string::npos);
    QVERIFY(r.out.find(
                "\n\n# Testing of elite configurations: 1 \n# Testing iteration configurations: FALSE \n") !=
            std::string::npos);
    QVERIFY(r.out.ends_with(" UTC: No test instances, skip testing\n"));
    // Every experiment in the log.
    QCOMPARE(ExperimentLog::read(f.path("run.log")).size(),
             static_cast<std::size_t>(std::stoll(out[0].substr(2))));
}

void TestTuningRun::progressOnStandardError() {
    ScenarioFolder f;
    TuningRun::Options o = f.options("");
    o.quiet = false;
    const Ran r = run(o);
    QCOMPARE(r.status, TuningRun::kDone);
    const std::vector<std::string> err = lines(r.err);
    QVERIFY(err.size() >= 2);
    for (std::size_t k = 0; k < err.size(); ++k) { // a line per iteration
        const std::string head = "# iteration " + std::to_string(k + 1) + ": ";
        QVERIFY2(err[k].starts_with(head) &&
                     err[k].find(" of 200 experiments used, best so far ") != std::string::npos &&
                     err[k].ends_with(" s left"),
                 err[k].c_str());
    }
}

void TestTuningRun::refusesUnsupportedOptions() {
    ScenarioFolder f;
    const TuningRun::Options o = f.options("maxTime = 3600\ndigits = 4\ncapping = TRUE");
    const Ran r = run(o);
    QCOMPARE(r.status, TuningRun::kBadInput);
    QVERIFY(r.out.empty());
    // One line per option, then what to do; nothing ran.
    const std::vector<std::string> err = lines(r.err);
    QCOMPARE(err.size(), std::size_t{3});
    QCOMPARE(err[0],
             "dtf tune: " + o.scenario +
                 ":6: maxTime = 3600: dtf does not support it (dtf has no time budget; give the budget as "
                 "maxExperiments)");
    QCOMPARE(err[1],
             "dtf tune: " + o.scenario +
                 ":8: capping = TRUE: dtf does not support it (dtf has no adaptive capping: it races on "
                 "costs alone)");
    QCOMPARE(err[2], "dtf tune: " + o.scenario +
                         ": not run; remove these options, or add --ignore-unsupported to run without them");
    QVERIFY(!QFile::exists(QString::fromStdString(o.log)));
}

void TestTuningRun::ignoresUnsupportedOptionsWhenTold() {
    ScenarioFolder f;
    TuningRun::Options o = f.options("testType = \"t-test\"");
    o.ignoreUnsupported = true;
    const Ran r = run(o);
    QCOMPARE(r.status, TuningRun::kDone);
    QCOMPARE(lines(r.err),
             std::vector<std::string>{"dtf tune: warning: " + o.scenario +
                                      ":6: testType = \"t-test\": dtf does not support it (dtf races "
                                      "with the Friedman test (F-test) only, not the t-tests); "
                                      "ignored (--ignore-unsupported)"});
    QVERIFY(r.out.find("# Best configurations as commandlines") != std::string::npos);
}

void TestTuningRun::dropsForbiddenInitialConfigurations() {
    ScenarioFolder f;
    f.write("forbidden.txt", "# the far one\nx < -3\n");
    const Ran r =
        run(f.options("forbiddenFile = \"./forbidden.txt\"\nconfigurationsFile = \"./configurations.txt\""));
    QCOMPARE(r.status, TuningRun::kDone);
    QCOMPARE(lines(r.err), std::vector<std::string>{"dtf tune: warning: " + f.path("configurations.txt") +
                                                    ":4: the initial configuration is forbidden by " +
                                                    f.path("forbidden.txt") + ":2 (x < -3); dropped"});
    // The one left is configuration 1, raced first.
    const std::vector<Experiment> log = ExperimentLog::read(f.path("run.log"));
    QVERIFY(!log.empty());
    QCOMPARE(log.front().configuration, 1);
    std::ifstream in(f.path("run.log"));
    std::string first;
    std::getline(in, first);
    QCOMPARE(nlohmann::json::parse(first).value("switches", ""),
             std::string("--x 1.3 --n 7 --algo b --y 0.2"));
}

void TestTuningRun::existingLogNeedsResume() {
    ScenarioFolder f;
    TuningRun::Options o = f.options("");
    o.json = true;
    const Ran first = run(o);
    QCOMPARE(first.status, TuningRun::kDone);
    const Ran again = run(o);
    QCOMPARE(again.status, TuningRun::kBadInput);
    QCOMPARE(again.err,
             "dtf tune: " + o.log + " exists (a run's log): add --resume to continue it, or remove it\n");
    QVERIFY(again.out.empty());
    // Resumed, the finished run is replayed from its log to the same elites.
    o.resume = true;
    const Ran resumed = run(o);
    QCOMPARE(resumed.status, TuningRun::kDone);
    QCOMPARE(nlohmann::json::parse(resumed.out)["elites"].dump(),
             nlohmann::json::parse(first.out)["elites"].dump());
    // Without --log, the log is dtf-tune.log in execDir (the scenario's folder).
    o.log.clear();
    o.resume = false;
    QCOMPARE(run(o).status, TuningRun::kDone);
    QVERIFY(QFile::exists(QString::fromStdString(f.path("dtf-tune.log"))));
    QCOMPARE(run(o).err, "dtf tune: " + f.path("dtf-tune.log") +
                             " exists (a run's log): add --resume to continue it, or remove it\n");
}

void TestTuningRun::commandLineOverridesTheScenario() {
    // --seed and --parallel override the scenario's; the number of target runs at a time changes nothing.
    ScenarioFolder f;
    TuningRun::Options scenarioSeed = f.options("seed = 11\nparallel = 1");
    scenarioSeed.json = true;
    const Ran a = run(scenarioSeed);
    TuningRun::Options overridden = f.options("seed = 5\nparallel = 1");
    overridden.log = f.path("overridden.log");
    overridden.json = true;
    overridden.seed = 11;
    overridden.parallel = 3;
    const Ran b = run(overridden);
    QCOMPARE(a.status, TuningRun::kDone);
    QCOMPARE(b.status, TuningRun::kDone);
    QCOMPARE(nlohmann::json::parse(b.out)["elites"].dump(), nlohmann::json::parse(a.out)["elites"].dump());
    QCOMPARE(nlohmann::json::parse(b.out)["log"].get<std::string>(), overridden.log);
}

void TestTuningRun::quietScenarioPrintsNothing() {
    // The scenario's quiet silences everything, as irace's: progress, notes and the report; --json still
    // prints.
    ScenarioFolder f;
    TuningRun::Options o = f.options("quiet = TRUE");
    o.quiet = false;
    const Ran r = run(o);
    QCOMPARE(r.status, TuningRun::kDone);
    QVERIFY2(r.out.empty(), r.out.c_str());
    QVERIFY2(r.err.empty(), r.err.c_str());
    o.log = f.path("json.log");
    o.json = true;
    const Ran j = run(o);
    QCOMPARE(j.status, TuningRun::kDone);
    QVERIFY(nlohmann::json::parse(j.out).contains("elites"));
}

void TestTuningRun::badInputIsOneLine_data() {
    QTest::addColumn<QString>("extra");
    QTest::addColumn<QString>("named");
    QTest::newRow("scenario") << QStringLiteral("digits = four")
                              << QStringLiteral("scenario.txt:6: digits = four: a value is a quoted text");
    QTest::newRow("forbidden file") << QStringLiteral("forbiddenFile = \"./none.txt\"")
                                    << QStringLiteral("none.txt: cannot be read");
    QTest::newRow("configurations file")
        << QStringLiteral("configurationsFile = \"./instances.txt\"")
        << QStringLiteral("instances.txt:1: column 1: \"inst1\" is not a parameter");
    QTest::newRow("budget") << QStringLiteral("maxExperiments = 50")
                            << QStringLiteral("maxExperiments = 50 is too small");
    QTest::newRow("nbConfigurations")
        << QStringLiteral("nbConfigurations = 300\nnbExperimentsPerIteration = 100")
        << QStringLiteral(
               "no race could run: the budget per iteration is too small for nbConfigurations = 300");
}

void TestTuningRun::badInputIsOneLine() {
    QFETCH(QString, extra);
    QFETCH(QString, named);
    ScenarioFolder f;
    const Ran r = run(f.options(extra.toStdString()));
    QCOMPARE(r.status, TuningRun::kBadInput);
    QVERIFY(r.out.empty());
    QCOMPARE(lines(r.err).size(), std::size_t{1});
    QVERIFY2(r.err.starts_with("dtf tune: ") && QString::fromStdString(r.err).contains(named), r.err.c_str());
}

void TestTuningRun::failingTargetRunner() {
    // Retries are irace's notes on standard error; the error names the log that --resume continues.
    ScenarioFolder f;
    f.executable("failing-runner", "#!/bin/sh\necho oops\nexit 3\n");
    const TuningRun::Options o =
        f.options("targetRunner = \"./failing-runner\"\ntargetRunnerRetries = 1\nparallel = 1");
    const Ran r = run(o);
    QCOMPARE(r.status, TuningRun::kFailed);
    const std::vector<std::string> err = lines(r.err);
    QCOMPARE(err.size(), std::size_t{2});
    QVERIFY2(err[0].starts_with("# ") &&
                 err[0].find(" UTC: Retrying (1 left): target runner exited with status 3: ") !=
                     std::string::npos,
             err[0].c_str());
    QVERIFY2(
        err[1].starts_with("dtf tune: target runner exited with status 3: ") &&
            err[1].ends_with("(after 1 retry) (the run so far is in " + o.log + "; --resume continues it)"),
        err[1].c_str());
}

void TestTuningRun::failingTestingPhase() {
    // A runner that fails on test instances only (ids 1t, 2t, ...): the tuning is done and kept.
    ScenarioFolder f;
    f.executable("test-fails", "#!/bin/sh\ncase \"$2\" in *t) echo nope; exit 1;; esac\necho 1\n");
    const TuningRun::Options o =
        f.options("targetRunner = \"./test-fails\"\ntestInstancesFile = \"./test-instances.txt\"");
    const Ran r = run(o);
    QCOMPARE(r.status, TuningRun::kFailed);
    QVERIFY(r.out.empty());
    QVERIFY2(r.err.starts_with("dtf tune: testing: target runner exited with status 1: ") &&
                 r.err.ends_with(" (the tuning itself is complete in " + o.log + ")\n"),
             r.err.c_str());
}

QTEST_GUILESS_MAIN(TestTuningRun)
#include "tst_tuningrun.moc"

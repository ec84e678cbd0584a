// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Iterated F-race: parameter files, sampling, budget, tuning a synthetic target, determinism
// across threads, and a killed run resumed.
#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/tuning/ExperimentLog.h"
#include "core/tuning/IteratedRace.h"
#include "core/tuning/TargetRunner.h"
#include "core/tuning/TuningSpace.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <map>
#include <set>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace dtf::core;

namespace {
// A mixed space with a conditional parameter: the optimum is x = 1.3, n = 7, algo = b, y = 0.2.
const char* const kSynthetic = R"(# a synthetic space
x     "--x "    r (-5, 5)
n     "--n "    i (0, 20)
algo  "--algo " c (a, b, c)
y     "--y "    r (0, 1)        | algo == "b"
level "--level " o (low, mid, high)
)";

double syntheticCost(const TuningSpace& s, const Configuration& c, int instance, std::uint64_t seed) {
    const double x = c[static_cast<std::size_t>(s.indexOf("x"))].number;
    const double n = c[static_cast<std::size_t>(s.indexOf("n"))].number;
    const std::string algo = c[static_cast<std::size_t>(s.indexOf("algo"))].text;
    const std::string level = c[static_cast<std::size_t>(s.indexOf("level"))].text;
    double cost = (x - 1.3) * (x - 1.3) + (n - 7) * (n - 7) / 10.0 + (level == "mid" ? 0.0 : 3.0);
    if (algo == "b") {
        const double y = c[static_cast<std::size_t>(s.indexOf("y"))].number;
        cost += 4.0 * (y - 0.2) * (y - 0.2);
    } else {
        cost += 2.0;
    }
    // Noise that depends on the instance and seed only: the same experiment always costs the same.
    dtf::base::RandomGenerator noise(seed * 1000003ULL + static_cast<std::uint64_t>(instance));
    return cost + 0.1 * noise.normal() + 0.05 * instance;
}

Scenario scenario(long long budget, std::uint64_t seed) {
    Scenario s;
    s.maxExperiments = budget;
    s.seed = seed;
    s.digits = 4;
    return s;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
} // namespace

class TestTuning : public QObject {
    Q_OBJECT

private slots:
    void parsesAParameterFile();
    void expressions();
    void fsmGrammarFromItsOwnFile();
    void badParameterFiles_data();
    void badParameterFiles();
    void modelUpdateRules();
    void budgetFormulas();
    void budgetNeverExceeded();
    void findsTheOptimum();
    void sameResultOnAnyNumberOfThreads();
    void killedAndResumed();
    void cancelAndResume();
    void cancelDuringAStepDropsTheStep();
    void raceMechanics();
    void targetRunnerFailuresAreNamed_data();
    void targetRunnerFailuresAreNamed();
};

void TestTuning::parsesAParameterFile() {
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    QCOMPARE(s.parameters().size(), std::size_t{5});
    QCOMPARE(s.freeCount(), 5);
    const TuningParameter& y = s.parameters()[3];
    QCOMPARE(y.flag, std::string("--y "));
    QVERIFY(y.condition.has_value());
    QCOMPARE(s.parameters()[2].values, (std::vector<std::string>{"a", "b", "c"}));
    QCOMPARE(s.parameters()[4].type, TuningParameter::Type::Ordinal);
    Configuration c{Value::of(1.25), Value::of(7.0), Value::of(std::string("b")), Value::of(0.5),
                    Value::of(std::string("mid"))};
    QVERIFY(s.problem(c).empty());
    QCOMPARE(s.commandLine(c), std::string("--x 1.25 --n 7 --algo b --y 0.5 --level mid"));
    c[2] = Value::of(std::string("a"));
    QVERIFY(s.problem(c).find("y is inactive") != std::string::npos);
    c[3] = Value::na();
    QVERIFY(s.problem(c).empty());
}

void TestTuning::expressions() {
    const auto eval = [](const std::string& e, std::map<std::string, Value> v) {
        return Expression::parse(e).evaluate(
            [&](const std::string& n) { return v.count(n) ? v[n] : Value::na(); });
    };
    QVERIFY(isTrue(eval("S0 %in% c(8, 9)", {{"S0", Value::of(std::string("9"))}})));
    QVERIFY(!isTrue(eval("S0 %in% c(8, 9)", {{"S0", Value::of(std::string("1"))}})));
    QVERIFY(isTrue(eval("NumStates > 1 & NumConnections0 > 0",
                        {{"NumStates", Value::of(3.0)}, {"NumConnections0", Value::of(1.0)}})));
    QVERIFY(!isTrue(eval("a == 1", {}))); // NA is false
    QVERIFY(isTrue(eval("!(a == 1) || b >= 2.5", {{"a", Value::of(1.0)}, {"b", Value::of(2.5)}})));
    QVERIFY(isTrue(eval("as.numeric(S0) <= 5 && algo != \"x\"",
                        {{"S0", Value::of(std::string("4"))}, {"algo", Value::of(std::string("y"))}})));
    QCOMPARE(eval("NumStates-2", {{"NumStates", Value::of(4.0)}}).number, 2.0);
    QCOMPARE(eval("max(1, floor(n / 2)) %% 3", {{"n", Value::of(9.0)}}).number, 1.0);
    QVERIFY_THROWS_EXCEPTION(ExpressionError, Expression::parse("a == "));
    QVERIFY_THROWS_EXCEPTION(ExpressionError, Expression::parse("(a == 1"));
}

void TestTuning::fsmGrammarFromItsOwnFile() {
    // The TuttiFrutti grammar, written as an irace parameter file and read back, samples machines whose
    // command lines are valid AutoMoDe strings; no inactive parameter ever gets a value.
    for (const dtf::core::ParameterSpace* fsm :
         {&dtf::core::ParameterSpace::tuttiFrutti(), &dtf::core::ParameterSpace::chocolate()}) {
        const TuningSpace s = TuningSpace::parse(fsm->iraceParameterFile(), "grammar.txt");
        QCOMPARE(s.parameters().size(), fsm->space().parameters().size());
        // Uniform sampling goes through the race's own sampler: run iteration 1 only on a dummy target.
        Scenario one = scenario(5000, 9);
        one.nbIterations = 1;
        IteratedRace first(s, one, 10);
        const TuningResult r = first.run([&](const Configuration& c, int, int, std::uint64_t) {
            const std::string problem = s.problem(c);
            if (!problem.empty()) {
                throw std::logic_error(problem);
            }
            return static_cast<double>(dtf::core::parseFsmString(s.commandLine(c, 2)).states.size());
        });
        // irace's first race: N_1 = floor(B_1 / (firstTest + eachTest * min(5, 1))) = floor(5000 / 6) = 833
        // configurations, all sampled (no elites yet) and each passed the checks above.
        QCOMPARE(r.configurations.size(), std::size_t{833});
    }
}

void TestTuning::badParameterFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("syntax: no switch") << "a c (1, 2)\n"
                                       << "p.txt:1: expected the switch in quotes";
    QTest::newRow("syntax: no domain") << "a \"--a \" i 1 2\n"
                                       << "p.txt:1: expected the domain";
    QTest::newRow("unknown type") << "a \"--a \" x (1, 2)\n"
                                  << "p.txt:1: parameter a: unknown type \"x\"";
    QTest::newRow("unknown parameter in a condition")
        << "a \"--a \" c (1, 2)\nb \"--b \" i (1, 5) | c == 1\n"
        << "p.txt:2: parameter b: \"c\" in \"c == 1\" is not a parameter";
    QTest::newRow("empty domain") << "a \"--a \" c ()\n"
                                  << "p.txt:1: parameter a: empty domain";
    QTest::newRow("empty numeric domain") << "a \"--a \" r (5, 1)\n"
                                          << "p.txt:1: parameter a: empty domain";
    QTest::newRow("equal bounds") << "\n\na \"--a \" i (3, 3)\n"
                                  << "p.txt:3: parameter a: empty domain";
    QTest::newRow("condition syntax") << "a \"--a \" c (1, 2)\nb \"--b \" i (1, 5) | a == \n"
                                      << "p.txt:2: parameter b: condition";
    QTest::newRow("twice") << "a \"--a \" c (1, 2)\na \"--a \" c (1, 2)\n"
                           << "p.txt:2: parameter a is defined twice";
    QTest::newRow("cycle") << "a \"--a \" c (1, 2) | b == 1\nb \"--b \" c (1, 2) | a == 1\n"
                           << "cycle";
    QTest::newRow("log of zero") << "a \"--a \" r,log (0, 2)\n"
                                 << "positive lower bound";
    QTest::newRow("nothing") << "# only a comment\n"
                             << "p.txt: no parameters";
}

void TestTuning::badParameterFiles() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    try {
        TuningSpace::parse(text.toStdString(), "p.txt");
        QFAIL("accepted");
    } catch (const ParameterFileError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(expected), e.what());
    }
}

void TestTuning::modelUpdateRules() {
    // p <- p (1 - (j-1)/N), p[v] += (j-1)/N, normalised; then (elitist) capped at 0.2^(1/d).
    std::vector<double> p{0.25, 0.25, 0.25, 0.25};
    SamplingModel::updateProbabilities(p, 2, 3, 4, 6, false);
    QVERIFY(std::abs(p[2] - (0.25 * 0.5 + 0.5)) < 1e-12);
    QVERIFY(std::abs(p[0] - 0.125) < 1e-12);
    // With d = 1 the cap is 0.2: 0.025 0.025 0.95 -> 0.025 0.025 0.2 -> normalised 0.1 0.1 0.8.
    std::vector<double> q{0.1, 0.1, 0.8};
    SamplingModel::updateProbabilities(q, 2, 4, 4, 1, true);
    QVERIFY(std::abs(q[0] - 0.1) < 1e-12 && std::abs(q[1] - 0.1) < 1e-12 && std::abs(q[2] - 0.8) < 1e-12);
    // With d = 6 the cap 0.2^(1/6) = 0.765 leaves 0.25 0.25 0.5 (after j = 2 of 4 towards value 2) as it is.
    std::vector<double> r{1.0 / 3, 1.0 / 3, 1.0 / 3};
    SamplingModel::updateProbabilities(r, 2, 2, 4, 6, true);
    QVERIFY(std::abs(r[2] - (0.75 / 3 + 0.25)) < 1e-12);
    // sigma <- sigma (1 / N_new)^(1/d).
    QVERIFY(std::abs(SamplingModel::shrunkSigma(2.0, 16, 4) - 1.0) < 1e-12);
    QVERIFY(std::abs(SamplingModel::shrunkSigma(2.0, 16, 2) - 0.5) < 1e-12);
}

void TestTuning::budgetFormulas() {
    // The peer run of docs/iterated-frace.md ("The peer scenario"): B = 2000, d = 6, N^min = N^iter = 4, mu'
    // = 5, T_e = T_n = 1.
    const TuningSpace s =
        TuningSpace::parse("a \"--a \" r (0, 1)\nb \"--b \" r (0, 1)\nc \"--c \" r (0, 1)\nd \"--d \" r (0, "
                           "1)\ne \"--e \" r (0, 1)\nf \"--f \" r (0, 1)\n",
                           "six.txt");
    QCOMPARE(RaceBudget::defaultIterations(6), 4);
    const RaceBudget r(scenario(2000, 1), s.freeCount());
    QCOMPARE(r.minimum(), 180LL); // 5 * 4 * 9
    QCOMPARE(r.configurationsFor(1, 500, 0, 0), 83);
    QCOMPARE(r.configurationsFor(2, 520, 8, 4), 61);
    QCOMPARE(r.configurationsFor(3, 614, 10, 4), 59);
    QCOMPARE(r.configurationsFor(4, 883, 13, 4), 66);
    QCOMPARE(r.configurationsFor(5, 303, 15, 4), 22);
    QCOMPARE(r.configurationsFor(6, 49, 17, 4), 6);
    QCOMPARE(r.configurationsFor(7, 17, 18, 4), 4);
    IteratedRace tooSmall(s, scenario(179, 1), 10);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             tooSmall.run([](const Configuration&, int, int, std::uint64_t) { return 0.0; }));
}

void TestTuning::budgetNeverExceeded() {
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    for (const long long budget : {300LL, 777LL, 2000LL}) {
        IteratedRace race(s, scenario(budget, 3), 12);
        const TuningResult r = race.run([&](const Configuration& c, int, int i, std::uint64_t seed) {
            return syntheticCost(s, c, i, seed);
        });
        QVERIFY2(r.used <= budget, qPrintable(QString("%1 used of %2").arg(r.used).arg(budget)));
        QCOMPARE(static_cast<long long>(r.experiments.size()), r.used);
        QVERIFY(r.used > budget / 2);
        QVERIFY(r.iterations >= 2);
        QVERIFY(!r.elites.empty() && r.elites.size() <= 4);
        for (const Configuration& c : r.configurations) {
            QVERIFY(s.problem(c).empty());
        }
    }
}

void TestTuning::findsTheOptimum() {
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    int near = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        IteratedRace race(s, scenario(2000, seed), 20);
        const TuningResult r = race.run(
            [&](const Configuration& c, int, int i, std::uint64_t sd) { return syntheticCost(s, c, i, sd); });
        const Configuration& b = r.best();
        const bool ok = b[2].text == "b" && b[4].text == "mid" && std::abs(b[0].number - 1.3) < 0.4 &&
                        std::abs(b[1].number - 7.0) <= 1.0 && std::abs(b[3].number - 0.2) < 0.25;
        qInfo("seed %d: best %s", static_cast<int>(seed), s.commandLine(b).c_str());
        near += ok;
    }
    QVERIFY2(near >= 9, qPrintable(QString("near the optimum in %1 of 10 seeds").arg(near)));
}

void TestTuning::sameResultOnAnyNumberOfThreads() {
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    std::vector<TuningResult> results;
    for (const int threads : {1, 3}) {
        Scenario sc = scenario(600, 11);
        sc.parallel = threads;
        IteratedRace race(s, sc, 10);
        results.push_back(race.run([&](const Configuration& c, int, int i, std::uint64_t seed) {
            std::this_thread::sleep_for(std::chrono::microseconds((seed % 7) * 20)); // arrive out of order
            return syntheticCost(s, c, i, seed);
        }));
    }
    QCOMPARE(results[0].elites, results[1].elites);
    QCOMPARE(results[0].experiments, results[1].experiments);
}

void TestTuning::killedAndResumed() {
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    const auto target = [&](const Configuration& c, int, int i, std::uint64_t seed) {
        return syntheticCost(s, c, i, seed);
    };
    QTemporaryDir dir;
    const std::string whole = dir.filePath("whole.log").toStdString();
    const std::string killed = dir.filePath("killed.log").toStdString();
    IteratedRace uninterrupted(s, scenario(1500, 21), 15);
    uninterrupted.setLog(whole);
    const TuningResult a = uninterrupted.run(target);

    const pid_t child = fork();
    if (child == 0) { // killed (SIGKILL) after 700 experiments, in the middle of a race
        IteratedRace r(s, scenario(1500, 21), 15);
        r.setLog(killed);
        int count = 0;
        r.run([&](const Configuration& c, int id, int i, std::uint64_t seed) {
            if (++count == 700) {
                std::raise(SIGKILL);
            }
            return target(c, id, i, seed);
        });
        _exit(0);
    }
    int status = 0;
    QCOMPARE(waitpid(child, &status, 0), child);
    QVERIFY(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    const std::size_t before = ExperimentLog::read(killed).size();
    QVERIFY2(before > 0 && before < 700, qPrintable(QString::number(before)));
    { // and a last line cut short, as a kill during a write would leave it
        std::ofstream out(killed, std::ios::app);
        out << "{\"configuration\": 12, \"ent";
    }
    int ran = 0;
    IteratedRace resumed(s, scenario(1500, 21), 15);
    resumed.setLog(killed);
    const TuningResult b = resumed.run([&](const Configuration& c, int id, int i, std::uint64_t seed) {
        ++ran;
        return target(c, id, i, seed);
    });
    QCOMPARE(b.elites, a.elites);
    QCOMPARE(b.experiments, a.experiments);
    QCOMPARE(static_cast<long long>(ran) + static_cast<long long>(before), a.used); // nothing run twice
    QCOMPARE(readFile(killed), readFile(whole));
    QVERIFY(readFile(killed + ".checkpoint").find("\"experiments\":" + std::to_string(a.used)) !=
            std::string::npos);
}

void TestTuning::cancelAndResume() {
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    const auto target = [&](const Configuration& c, int, int i, std::uint64_t seed) {
        return syntheticCost(s, c, i, seed);
    };
    QTemporaryDir dir;
    const std::string log = dir.filePath("t.log").toStdString();
    std::stop_source stop;
    IteratedRace first(s, scenario(800, 4), 10);
    first.setLog(log);
    first.setStopToken(stop.get_token());
    long long seen = 0;
    first.onProgress([&](const TuningProgress& p) {
        seen = p.used;
        QVERIFY(p.used <= p.budget && p.alive > 0 && p.iteration >= 1);
        if (p.used > 300) {
            stop.request_stop();
        }
    });
    const TuningResult partial = first.run(target);
    QVERIFY(partial.cancelled);
    QVERIFY(partial.used < 800 && seen > 300);
    IteratedRace second(s, scenario(800, 4), 10);
    second.setLog(log);
    const TuningResult done = second.run(target);
    IteratedRace straight(s, scenario(800, 4), 10);
    QCOMPARE(done.elites, straight.run(target).elites);
}

void TestTuning::cancelDuringAStepDropsTheStep() {
    // A stop requested while a race step's experiments run (a cancel that does not wait for the step):
    // the step's costs are neither kept nor logged, and the resumed run ends as an uninterrupted one.
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    const auto target = [&](const Configuration& c, int, int i, std::uint64_t seed) {
        return syntheticCost(s, c, i, seed);
    };
    QTemporaryDir dir;
    const std::string log = dir.filePath("t.log").toStdString();
    std::stop_source stop;
    IteratedRace first(s, scenario(800, 4), 10);
    first.setLog(log);
    first.setStopToken(stop.get_token());
    long long batches = 0, loggedBefore = 0;
    const TuningResult partial =
        first.run(BatchTargetFunction([&](const std::vector<ExperimentRequest>& requests) {
            std::vector<double> costs;
            for (const ExperimentRequest& r : requests) {
                costs.push_back(target(*r.configuration, r.configurationId, r.instance, r.seed));
            }
            if (++batches == 20) {
                loggedBefore = static_cast<long long>(ExperimentLog::read(log).size());
                stop.request_stop(); // while this step "runs"
            }
            return costs;
        }));
    QVERIFY(partial.cancelled);
    QCOMPARE(batches, 20LL);
    QCOMPARE(static_cast<long long>(ExperimentLog::read(log).size()), loggedBefore); // step 20 not logged
    QCOMPARE(static_cast<long long>(partial.experiments.size()), loggedBefore);
    IteratedRace second(s, scenario(800, 4), 10);
    second.setLog(log);
    const TuningResult done = second.run(target);
    IteratedRace straight(s, scenario(800, 4), 10);
    const TuningResult whole = straight.run(target);
    QCOMPARE(done.elites, whole.elites);
    QCOMPARE(done.experiments, whole.experiments);
}

void TestTuning::raceMechanics() {
    // One race (nbIterations 1) read back from its experiment log: irace's F-race steps. First test after
    // 4 entries, then a test every 2: so a configuration is only ever dropped after entries 4, 6, 8, ...;
    // every configuration runs its entries in order, without gaps; the survivors only shrink; N_1 =
    // floor(600 / (mu + eachTest min(5, 1))) = floor(600 / 7) = 85 configurations start (irace's mu, 5, not
    // firstTest); the race ends with the budget (less left than a step needs) or at the minimum of
    // survivors, floor(2 + log2 5) = 4. The target is mostly noise of each configuration's own (a small
    // trend under it), so that the tests drop configurations a few at a time over many steps, not all but
    // one at the first.
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    const auto noisy = [&](const Configuration& c, int id, int i, std::uint64_t seed) {
        dtf::base::RandomGenerator own(seed * 1000003ULL + static_cast<std::uint64_t>(id));
        return 0.2 * syntheticCost(s, c, i, seed) + own.normal();
    };
    Scenario sc = scenario(600, 31);
    sc.nbIterations = 1;
    sc.firstTest = 4;
    sc.eachTest = 2;
    sc.elitistLimit = 0; // no stop after tests without elimination: the race runs on to the budget
    QTemporaryDir dir;
    const std::string log = dir.filePath("race.log").toStdString();
    IteratedRace race(s, sc, 10);
    race.setLog(log);
    const TuningResult r = race.run(noisy);
    const std::vector<Experiment> xs = ExperimentLog::read(log);
    QVERIFY(!xs.empty() && static_cast<long long>(xs.size()) <= 600);
    int first = xs[0].entry, last = xs[0].entry;
    std::map<int, std::set<int>> entriesOf; // configuration -> entries it ran
    std::map<int, std::set<int>> aliveAt;   // entry -> configurations that ran it
    for (const Experiment& x : xs) {
        first = std::min(first, x.entry);
        last = std::max(last, x.entry);
        QVERIFY2(entriesOf[x.configuration].insert(x.entry).second, "an experiment ran twice");
        aliveAt[x.entry].insert(x.configuration);
    }
    QCOMPARE(static_cast<int>(entriesOf.size()), 85);
    for (const auto& [configuration, entries] : entriesOf) {
        // In order from the first entry, no gaps, and at least up to the first test.
        QCOMPARE(*entries.begin(), first);
        QCOMPARE(*entries.rbegin() - first + 1, static_cast<int>(entries.size()));
        QVERIFY(static_cast<int>(entries.size()) >= sc.firstTest);
    }
    int testsThatDropped = 0;
    for (int e = first; e < last; ++e) {
        const std::set<int>& now = aliveAt.at(e);
        const std::set<int>& next = aliveAt.at(e + 1);
        QVERIFY(std::includes(now.begin(), now.end(), next.begin(), next.end())); // survivors only shrink
        const int done = e - first + 1; // entries seen before the step to e + 1
        const bool test = done >= sc.firstTest && (done - sc.firstTest) % sc.eachTest == 0;
        if (!test) {
            QVERIFY2(next == now, qPrintable(QStringLiteral("dropped after entry %1, not a test").arg(done)));
        }
        testsThatDropped += test && next != now;
        // The stop rule at every step, not only at the end: a step past the first test runs only while
        // more than the minimum of survivors (4) are alive.
        if (done + 1 > sc.firstTest) {
            QVERIFY2(next.size() > 4,
                     qPrintable(
                         QStringLiteral("entry %1 run by %2 configurations").arg(done + 1).arg(next.size())));
        }
    }
    // The schedule was exercised: several tests dropped configurations, over more steps than one test's.
    QVERIFY2(testsThatDropped >= 3, qPrintable(QString::number(testsThatDropped)));
    QVERIFY2(last - first + 1 >= sc.firstTest + 3 * sc.eachTest,
             qPrintable(QString::number(last - first + 1)));
    QCOMPARE(r.experiments.size(), xs.size());
    // The stop rule: the race ended with at most the minimum of survivors, or with less budget left than
    // the next step needs. The survivors are the run's elites (one race, one iteration).
    const int survivors = static_cast<int>(r.elites.size());
    const long long left = 600 - static_cast<long long>(xs.size());
    QVERIFY(survivors >= 1);
    QVERIFY2(survivors <= 4 || left < survivors * sc.eachTest,
             qPrintable(QStringLiteral("%1 survivors, %2 experiments left").arg(survivors).arg(left)));
    // The ones that ran the last entry include them.
    for (int id : r.elites) {
        QVERIFY(aliveAt.at(last).count(id) == 1);
    }
}

void TestTuning::targetRunnerFailuresAreNamed_data() {
    // A target runner as irace calls it; each way of failing gives an error that names the call and the
    // problem, never a cost.
    QTest::addColumn<QString>("script");
    QTest::addColumn<QString>("expected");
    QTest::newRow("a cost") << "echo 1.5"
                            << "";
    QTest::newRow("a cost and a time") << "echo 2.5 0.3"
                                       << "";
    QTest::newRow("non-zero exit") << "echo 1.0; exit 3"
                                   << "exited with status 3";
    QTest::newRow("not a number") << "echo fast"
                                  << "not a number";
    QTest::newRow("nothing printed") << "true"
                                     << "printed no cost";
    QTest::newRow("three numbers") << "echo 1 2 3"
                                   << "more than two numbers";
    QTest::newRow("killed") << "kill -9 $$"
                            << "killed by signal 9";
}

void TestTuning::targetRunnerFailuresAreNamed() {
    QFETCH(QString, script);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const std::string runner = dir.filePath(QStringLiteral("runner.sh")).toStdString();
    {
        std::ofstream f(runner);
        f << "#!/bin/sh\n" << script.toStdString() << "\n";
    }
    ::chmod(runner.c_str(), 0755);
    const TuningSpace s = TuningSpace::parse(kSynthetic, "synthetic.txt");
    const TargetRunner run(runner, dir.path().toStdString(), {"instance-1"}, s, 4);
    const Configuration c{Value::of(1.25), Value::of(7.0), Value::of(std::string("a")), Value::na(),
                          Value::of(std::string("mid"))};
    if (expected.isEmpty()) {
        const double cost = run(c, 1, 0, 7);
        QCOMPARE(cost, script.contains(QStringLiteral("2.5")) ? 2.5 : 1.5);
        return;
    }
    try {
        (void)run(c, 1, 0, 7);
        QFAIL("a failing target runner gave a cost");
    } catch (const TargetRunnerError& e) {
        const QString what = QString::fromUtf8(e.what());
        QVERIFY2(what.contains(expected, Qt::CaseInsensitive), e.what());
        QVERIFY2(what.contains(QStringLiteral("runner.sh")), e.what()); // the call is named
    }
}

QTEST_GUILESS_MAIN(TestTuning)
#include "tst_tuning.moc"

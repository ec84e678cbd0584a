// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// AutoMoDe's FSM strings, the parameter spaces of the module sets and the controller file.
#include "core/control/ControllerFile.h"
#include "core/control/FsmExplanation.h"
#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/tuning/SamplingModel.h"
#include "sim/control/StateMachineController.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace dtf;
using core::formatFsmString;
using core::parseFsmString;

namespace {
// The reference's examples (strings as AutoMoDe's tools write them; docs/model.md, "FSM strings"), with the
// sloppy Chocolate one corrected.
const char* const kAggregation =
    "--nstates 2 --s0 8 --vel0 1.0 --cle0 4 --clr0 6 --n0 1 --n0x0 0 --c0x0 7 --p0x0 0.6 --l0x0 2 --s1 8 "
    "--vel1 1.0 --cle1 6 --clr1 2 --n1 4 --n1x0 0 --c1x0 5 --p1x0 0.29 --n1x1 0 --c1x1 2 --p1x1 0.66 "
    "--n1x2 0 --c1x2 1 --p1x2 0.51 --n1x3 0 --c1x3 3 --p1x3 4 --w1x3 4.44";
const char* const kForaging =
    "--nstates 2 --s0 8 --vel0 1.0 --cle0 6 --clr0 2 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.68 --n0x1 0 --c0x1 3 "
    "--p0x1 9 --w0x1 11.34 --s1 9 --vel1 1.0 --cle1 6 --clr1 1 --n1 3 --n1x0 0 --c1x0 2 --p1x0 0.09 --n1x1 0 "
    "--c1x1 7 --p1x1 0.41 --l1x1 4 --n1x2 0 --c1x2 7 --p1x2 0.09 --l1x2 1";
const char* const kChocolate =
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1.0 --s1 1 --n1 2 "
    "--n1x0 0 --c1x0 5 --p1x0 0.25 --n1x1 0 --c1x1 1 --p1x1 1";
const char* const kPlaceholder = "--nstates 1 --s0 1 --cle0 4";
} // namespace

class TestControlFormats : public QObject {
    Q_OBJECT

private slots:
    void readsTheReferenceExamples();
    void roundTripOfExamples_data();
    void roundTripOfExamples();
    void tokenOrderDoesNotMatter();
    void unusedParametersIgnored();
    void malformedStrings_data();
    void malformedStrings();
    void randomMachinesRoundTrip();
    void parameterSpaceShape();
    void chocolateSpace();
    void iraceParameterFile();
    void explanation();
    void controllerFileRoundTrip();
    void controllerFileErrors_data();
    void controllerFileErrors();
};

void TestControlFormats::readsTheReferenceExamples() {
    const sim::StateMachine a = parseFsmString(kAggregation);
    QCOMPARE(a.states.size(), std::size_t{2});
    QCOMPARE(a.states[0].behaviour.type, sim::BehaviourType::ColourFollowing);
    QCOMPARE(a.states[0].behaviour.emitted, sim::Colour::Yellow);
    QCOMPARE(a.states[0].behaviour.colour, sim::Colour::Cyan);
    QCOMPARE(a.states[0].transitions.size(), std::size_t{1});
    QCOMPARE(a.states[0].transitions[0].destination, 1); // index 0 from state 0 is state 1
    QCOMPARE(a.states[0].transitions[0].condition.type, sim::ConditionType::ColourDetection);
    QCOMPARE(a.states[0].transitions[0].condition.colour, sim::Colour::Blue);
    QCOMPARE(a.states[0].transitions[0].condition.probability, 0.6);
    QCOMPARE(a.states[1].transitions.size(), std::size_t{4});
    QCOMPARE(a.states[1].transitions[3].destination, 0); // index 0 from state 1 is state 0
    QCOMPARE(a.states[1].transitions[3].condition.type, sim::ConditionType::NeighbourCount);
    QCOMPARE(a.states[1].transitions[3].condition.threshold, 4);
    QCOMPARE(a.states[1].transitions[3].condition.steepness, 4.44);

    const sim::StateMachine c = parseFsmString(kChocolate);
    QCOMPARE(c.states[0].behaviour.type, sim::BehaviourType::Attraction);
    QCOMPARE(c.states[0].behaviour.attraction, 5.0);
    QCOMPARE(c.states[0].behaviour.emitted, sim::Colour::Off); // no --cle: LEDs off

    const sim::StateMachine p = parseFsmString(kPlaceholder);
    QCOMPARE(p.states.size(), std::size_t{1});
    QVERIFY(p.states[0].transitions.empty());
}

void TestControlFormats::roundTripOfExamples_data() {
    QTest::addColumn<QString>("text");
    QTest::newRow("TuttiFrutti aggregation") << QString(kAggregation);
    QTest::newRow("TuttiFrutti foraging") << QString(kForaging);
    QTest::newRow("Chocolate aggregation") << QString(kChocolate);
    QTest::newRow("one stop state") << QString(kPlaceholder);
    QTest::newRow("exploration and repulsion")
        << QString("--nstates 3 --s0 0 --rwm0 17 --cle0 5 --n0 2 --n0x0 1 --c0x0 4 --p0x0 10 --w0x0 0 "
                   "--n0x1 0 --c0x1 2 --p0x1 0 --s1 5 --rep1 1.25 --cle1 0 --n1 1 --n1x0 1 --c1x0 5 --p1x0 1 "
                   "--s2 9 --vel2 1 --cle2 6 --clr2 3 --n2 1 --n2x0 0 --c2x0 7 --p2x0 0.5 --l2x0 6");
}

void TestControlFormats::roundTripOfExamples() {
    QFETCH(QString, text);
    const sim::StateMachine m = parseFsmString(text.toStdString());
    const std::string canonical = formatFsmString(m);
    QCOMPARE(parseFsmString(canonical), m);
    QCOMPARE(formatFsmString(parseFsmString(canonical)), canonical); // canonical is a fixed point
}

void TestControlFormats::tokenOrderDoesNotMatter() {
    const sim::StateMachine m = parseFsmString(kAggregation);
    // The same pairs, reversed.
    std::vector<std::string> words;
    std::istringstream in(kAggregation);
    for (std::string w; in >> w;) {
        words.push_back(w);
    }
    std::string reversed;
    for (std::size_t i = words.size(); i >= 2; i -= 2) {
        reversed += words[i - 2] + " " + words[i - 1] + " ";
    }
    QCOMPARE(parseFsmString(reversed), m);
}

void TestControlFormats::unusedParametersIgnored() {
    // AutoMoDe's builder only looks for what each module reads: leftovers are harmless.
    const sim::StateMachine m =
        parseFsmString("--nstates 1 --s0 0 --rwm0 5 --att0 3 --clr0 2 --n0 3 --n0x0 7 --s1 4 --cle0 4");
    QCOMPARE(m.states.size(), std::size_t{1});
    QCOMPARE(m.states[0].behaviour.attraction, 0.0);
    QCOMPARE(m.states[0].behaviour.colour, sim::Colour::Off);
    QCOMPARE(formatFsmString(m), std::string("--nstates 1 --s0 0 --rwm0 5 --cle0 4"));
}

void TestControlFormats::malformedStrings_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("culprit"); // must appear in the message
    const QString two =
        "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 1 --n1 1 --n1x0 0 --c1x0 5 ";
    QTest::newRow("empty") << ""
                           << "empty";
    QTest::newRow("no --nstates") << "--s0 1"
                                  << "--nstates";
    QTest::newRow("5 states") << "--nstates 5 --s0 1"
                              << "--nstates 5";
    QTest::newRow("0 states") << "--nstates 0"
                              << "--nstates 0";
    QTest::newRow("states not a number") << "--nstates two --s0 1"
                                         << "--nstates two";
    QTest::newRow("unknown behaviour id 7") << "--nstates 1 --s0 7"
                                            << "--s0 7";
    QTest::newRow("unknown behaviour id 12") << "--nstates 1 --s0 12"
                                             << "unknown behaviour";
    QTest::newRow("missing behaviour") << "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1"
                                       << "--s1";
    QTest::newRow("missing rwm") << "--nstates 1 --s0 0 --cle0 4"
                                 << "--rwm0";
    QTest::newRow("rwm 0") << "--nstates 1 --s0 0 --rwm0 0"
                           << "--rwm0 0";
    QTest::newRow("rwm 101") << "--nstates 1 --s0 0 --rwm0 101"
                             << "--rwm0 101";
    QTest::newRow("rwm not an integer") << "--nstates 1 --s0 0 --rwm0 2.5"
                                        << "integer";
    QTest::newRow("missing att") << "--nstates 1 --s0 4"
                                 << "--att0";
    QTest::newRow("att 5.5") << "--nstates 1 --s0 4 --att0 5.5"
                             << "--att0 5.5";
    QTest::newRow("missing clr") << "--nstates 1 --s0 8 --vel0 1"
                                 << "--clr0";
    QTest::newRow("clr 0") << "--nstates 1 --s0 8 --vel0 1 --clr0 0"
                           << "--clr0 0";
    QTest::newRow("LEDs red") << "--nstates 1 --s0 1 --cle0 3"
                              << "--cle0 3";
    QTest::newRow("missing transition count") << "--nstates 2 --s0 1 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1"
                                              << "--n0";
    QTest::newRow("5 transitions") << "--nstates 2 --s0 1 --n0 5 --s1 1"
                                   << "--n0 5";
    QTest::newRow("missing destination") << "--nstates 2 --s0 1 --n0 1 --c0x0 5 --p0x0 1 --s1 1"
                                         << "--n0x0";
    QTest::newRow("destination index 2 of 3 states") << "--nstates 3 --s0 1 --n0 1 --n0x0 2 --c0x0 5 --p0x0 "
                                                        "1 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1 --s2 1 "
                                                        "--n2 1 --n2x0 0 --c2x0 5 --p2x0 1"
                                                     << "--n0x0 2";
    QTest::newRow("destination 1 of 2 states")
        << "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 1 --c0x0 0 --p0x0 1.0 --s1 1 --n1 1 --n1x0 0 --c1x0 5 "
           "--p1x0 0.25"
        << "--n0x0 1";
    QTest::newRow("negative destination")
        << two.left(two.indexOf("--n0x0")) + "--n0x0 -1 --c0x0 5 --p0x0 0.5 "
                                             "--s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1"
        << "--n0x0 -1";
    QTest::newRow("unknown condition id 6") << QString(two).replace("--c1x0 5", "--c1x0 6") + "--p1x0 1"
                                            << "--c1x0 6";
    QTest::newRow("missing condition") << QString(two).replace("--c1x0 5 ", "") << "--c1x0";
    QTest::newRow("probability 1.5") << two + "--p1x0 1.5"
                                     << "--p1x0 1.5";
    QTest::newRow("negative probability") << two + "--p1x0 -0.1"
                                          << "--p1x0 -0.1";
    QTest::newRow("missing probability") << two << "--p1x0";
    QTest::newRow("neighbour threshold 0")
        << QString(two).replace("--c1x0 5", "--c1x0 3") + "--p1x0 0 --w1x0 2"
        << "--p1x0 0";
    QTest::newRow("steepness 25") << QString(two).replace("--c1x0 5", "--c1x0 4") + "--p1x0 3 --w1x0 25"
                                  << "--w1x0 25";
    QTest::newRow("missing steepness") << QString(two).replace("--c1x0 5", "--c1x0 3") + "--p1x0 3"
                                       << "--w1x0";
    QTest::newRow("colour detection without colour")
        << QString(two).replace("--c1x0 5", "--c1x0 7") + "--p1x0 1"
        << "--l1x0";
    QTest::newRow("stray token without value") << two + "--p1x0 1 --w1x0"
                                               << "--w1x0 has no value";
    QTest::newRow("flag followed by a flag") << "--nstates --s0 1"
                                             << "--nstates has no value";
    QTest::newRow("value without flag") << "--nstates 1 --s0 1 4"
                                        << "'4'";
    QTest::newRow("single dash") << "--nstates 1 -s0 1"
                                 << "'-s0'";
    QTest::newRow("unknown flag") << "--nstates 1 --s0 1 --colour0 4"
                                  << "--colour0";
    QTest::newRow("given twice") << "--nstates 1 --s0 1 --s0 0"
                                 << "--s0 is given twice";
    QTest::newRow("not a number") << "--nstates 1 --s0 4 --att0 nan"
                                  << "--att0 nan";
}

void TestControlFormats::malformedStrings() {
    QFETCH(QString, text);
    QFETCH(QString, culprit);
    try {
        const sim::StateMachine m = parseFsmString(text.toStdString());
        QFAIL(qPrintable("accepted: " + text + " -> " + QString::fromStdString(formatFsmString(m))));
    } catch (const core::FsmStringError& e) {
        const QString message = QString::fromUtf8(e.what());
        QVERIFY2(message.contains(culprit), qPrintable(message + "  (expected to name " + culprit + ")"));
        QVERIFY2(!message.contains('\n'), "one line");
    }
}

void TestControlFormats::randomMachinesRoundTrip() {
    // Machines drawn as the races draw their first configurations (reals to 2 decimals): valid, and back
    // through the FSM string and through fromMachine() to the very same configuration.
    dtf::base::RandomGenerator rng(2026);
    std::set<std::size_t> stateCounts;
    std::set<int> behaviours, conditions;
    for (const core::ParameterSpace* space :
         {&core::ParameterSpace::tuttiFrutti(), &core::ParameterSpace::chocolate()}) {
        for (int i = 0; i < 10000; ++i) {
            const core::Configuration c = core::sampleUniform(space->space(), rng, 2);
            QVERIFY2(space->space().problem(c).empty(), space->space().problem(c).c_str());
            const sim::StateMachine m = space->toMachine(c);
            QVERIFY2(m.problem().empty(), m.problem().c_str());
            const std::string text = formatFsmString(m);
            const sim::StateMachine back = parseFsmString(text);
            if (!(back == m)) {
                QFAIL(qPrintable(
                    QString::fromStdString("round trip changed " + text + " into " + formatFsmString(back))));
            }
            // The machine is what irace would pass a target runner for that configuration.
            QCOMPARE(parseFsmString(space->space().commandLine(c, 2)), m);
            const core::Configuration again = space->fromMachine(m);
            QVERIFY(again == c);
            stateCounts.insert(m.states.size());
            for (const auto& s : m.states) {
                behaviours.insert(static_cast<int>(s.behaviour.type));
                for (const auto& t : s.transitions) {
                    conditions.insert(static_cast<int>(t.condition.type));
                }
            }
        }
    }
    QCOMPARE(stateCounts, (std::set<std::size_t>{1, 2, 3, 4}));
    QCOMPARE(behaviours, (std::set<int>{0, 1, 2, 3, 4, 5, 8, 9}));
    QCOMPARE(conditions, (std::set<int>{0, 1, 2, 3, 4, 5, 7}));
}

void TestControlFormats::parameterSpaceShape() {
    const core::TuningSpace& tf = core::ParameterSpace::tuttiFrutti().space();
    // 1 + 4 states x (S, RWM, ATT, REP, VEL, CLE, CLR, NumConnections + 4 transitions x 8).
    QCOMPARE(tf.parameters().size(), std::size_t{1 + 4 * (8 + 4 * 8)});
    // Conditions refer only to parameters listed before them.
    for (std::size_t i = 0; i < tf.parameters().size(); ++i) {
        if (const auto& when = tf.parameters()[i].condition) {
            for (const std::string& name : when->names()) {
                const int j = tf.indexOf(name);
                QVERIFY2(j >= 0 && static_cast<std::size_t>(j) < i, tf.parameters()[i].name.c_str());
            }
        }
    }
    // The destination bound depends on the number of states.
    const int n = tf.indexOf("N1x0");
    core::Configuration c(tf.parameters().size(), core::Value::na());
    c[static_cast<std::size_t>(tf.indexOf("NumStates"))] = core::Value::of(3.0);
    QCOMPARE(tf.upperBound(n, c), 1.0);
    // Destination indices sampled over many machines stay below NumStates - 1 and reach it.
    // (Which destinations are active depends on the draws: count them, so that the bound is seen checked
    // on every machine size, not assumed from a seed that happens to draw some.)
    dtf::base::RandomGenerator rng(3);
    double largest = 0;
    std::map<int, int> checkedPerSize; // NumStates -> destinations checked
    for (int i = 0; i < 2000; ++i) {
        const core::Configuration s = core::sampleUniform(tf, rng, 2);
        const double states = s[0].number;
        for (std::size_t k = 0; k < tf.parameters().size(); ++k) {
            if (tf.parameters()[k].name.starts_with("N") &&
                tf.parameters()[k].name.find('x') != std::string::npos && !s[k].isNa()) {
                QVERIFY(s[k].number <= states - 2);
                largest = std::max(largest, s[k].number);
                ++checkedPerSize[static_cast<int>(states)];
            }
        }
    }
    QCOMPARE(largest, 2.0);
    // Machines of 2, 3 and 4 states have transitions (1 state has none), each checked many times.
    QCOMPARE(static_cast<int>(checkedPerSize.size()), 3);
    for (const auto& [size, checked] : checkedPerSize) {
        QVERIFY2(size >= 2 && checked > 100,
                 qPrintable(QStringLiteral("%1 states: %2").arg(size).arg(checked)));
    }
    // A parameter that is inactive but has a value is named.
    core::Configuration bad = core::ParameterSpace::tuttiFrutti().fromMachine(parseFsmString(kChocolate));
    const auto att3 = static_cast<std::size_t>(tf.indexOf("ATT3"));
    QVERIFY(bad[att3].isNa());
    bad[att3] = core::Value::of(2.0);
    QVERIFY(tf.problem(bad).find("ATT3") != std::string::npos);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, core::ParameterSpace::tuttiFrutti().toMachine(bad));
}

void TestControlFormats::chocolateSpace() {
    const core::ParameterSpace& ch = core::ParameterSpace::chocolate();
    QCOMPARE(ch.space().indexOf("CLE0"), -1);
    QCOMPARE(ch.space().indexOf("L0x0"), -1);
    // A TuttiFrutti machine with colours is not a Chocolate machine.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ch.fromMachine(parseFsmString(kAggregation)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ch.fromMachine(parseFsmString(kPlaceholder)));
    const sim::StateMachine m = parseFsmString(kChocolate);
    QCOMPARE(ch.toMachine(ch.fromMachine(m)), m);
}

void TestControlFormats::iraceParameterFile() {
    const std::string text = core::ParameterSpace::tuttiFrutti().iraceParameterFile();
    QVERIFY(text.find("NumStates \"--nstates \" i (1, 4)\n") != std::string::npos);
    QVERIFY(text.find("S2 \"--s2 \" c (0, 1, 4, 5, 8, 9) | NumStates > 2\n") != std::string::npos);
    QVERIFY(text.find("N1x2 \"--n1x2 \" i (0, \"NumStates-2\") | NumConnections1 > 2\n") !=
            std::string::npos);
    QVERIFY(text.find("B0x1 \"--p0x1 \" i (1, 10) | C0x1 == 3\n") != std::string::npos);
    QVERIFY(text.find("P3x3 \"--p3x3 \" r (0, 1) | C3x3 %in% c(0, 1, 2, 5, 7)\n") != std::string::npos);
    QVERIFY(text.find("VEL0 \"--vel0 \" c (1.0) | S0 %in% c(8, 9)\n") != std::string::npos);
}

void TestControlFormats::explanation() {
    const std::string words = core::explainStateMachine(parseFsmString(kAggregation));
    QVERIFY(words.find("State s0: color-following of cyan; LEDs yellow.") != std::string::npos);
    QVERIFY(words.find("-> s1 when blue is seen, with probability 0.6 per step.") != std::string::npos);
    QVERIFY(words.find("1 / (1 + exp(4.44 (4 - n)))") != std::string::npos);
}

void TestControlFormats::controllerFileRoundTrip() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("c.json").toStdString();
    core::ControllerDescription d;
    d.first = parseFsmString(kChocolate);
    d.second = parseFsmString(kPlaceholder);
    d.modules = "chocolate";
    d.note = "hand-made";
    d.save(path);
    const core::ControllerDescription back = core::ControllerDescription::load(path);
    QVERIFY(back.switched());
    QCOMPARE(back.first, d.first);
    QCOMPARE(*back.second, *d.second);
    QCOMPARE(back.modules, std::string("chocolate"));
    QCOMPARE(back.note, std::string("hand-made"));
    QVERIFY(static_cast<bool>(back.factory()));
    core::ControllerDescription single;
    single.first = parseFsmString(kAggregation);
    single.save(path); // replaces the file
    QVERIFY(!core::ControllerDescription::load(path).switched());
}

void TestControlFormats::controllerFileErrors_data() {
    QTest::addColumn<QString>("content");
    QTest::addColumn<QString>("culprit");
    QTest::newRow("not JSON") << "{nope"
                              << "not valid JSON";
    QTest::newRow("number too large") << R"({"format": "dtf-controller", "version": 1e999})"
                                      << "not valid JSON";
    QTest::newRow("not an object") << "[1]"
                                   << "JSON object";
    QTest::newRow("wrong format") << R"({"format": "x", "version": 1})"
                                  << "/format: must be \"dtf-controller\"";
    QTest::newRow("no version") << R"({"format": "dtf-controller"})"
                                << "/version: missing";
    QTest::newRow("future version")
        << R"({"format": "dtf-controller", "version": 9, "kind": "state-machine"})"
        << "/version: version 9 is newer than this program reads";
    QTest::newRow("unknown kind") << R"({"format": "dtf-controller", "version": 1, "kind": "neural"})"
                                  << "/kind: must be";
    QTest::newRow("no fsm") << R"({"format": "dtf-controller", "version": 1, "kind": "state-machine"})"
                            << "/fsm: missing";
    QTest::newRow("bad fsm") << R"({"format": "dtf-controller", "version": 1, "kind": "state-machine",
                                    "fsm": "--nstates 1 --s0 7"})"
                             << "/fsm: FSM string: --s0 7";
    QTest::newRow("switched without second")
        << R"({"format": "dtf-controller", "version": 1, "kind": "switched", "first": "--nstates 1 --s0 1"})"
        << "/second: missing";
    QTest::newRow("unknown modules")
        << R"({"format": "dtf-controller", "version": 1, "kind": "state-machine", "modules": "x",
              "fsm": "--nstates 1 --s0 1"})"
        << "/modules: must be";
}

void TestControlFormats::controllerFileErrors() {
    QFETCH(QString, content);
    QFETCH(QString, culprit);
    QTemporaryDir dir;
    const std::string path = dir.filePath("bad.json").toStdString();
    {
        std::ofstream out(path);
        out << content.toStdString();
    }
    try {
        core::ControllerDescription::load(path);
        QFAIL("accepted");
    } catch (const core::ControllerFileError& e) {
        const QString message = QString::fromUtf8(e.what());
        QVERIFY2(message.contains(QString::fromStdString(path)), qPrintable(message));
        QVERIFY2(message.contains(culprit), qPrintable(message + "  (expected " + culprit + ")"));
    }
    QVERIFY_THROWS_EXCEPTION(core::ControllerFileError, core::ControllerDescription::load(path + ".missing"));
}

QTEST_GUILESS_MAIN(TestControlFormats)
#include "tst_controlformats.moc"

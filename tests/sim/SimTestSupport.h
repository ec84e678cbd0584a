// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Small helpers shared by the simulator tests: controllers with fixed outputs, hand-made robot bodies and
// neighbour lists, and a tolerance check that prints both numbers when it fails.

#include "sim/Simulation.h"
#include "sim/control/RobotController.h"
#include "sim/robot/Epuck.h"

#include <QString>
#include <QTest>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

/// Fails the current test (and returns from the calling function) unless |actual - expected| <= tolerance.
#define DTF_VERIFY_NEAR(actual, expected, tolerance)                                                         \
    do {                                                                                                     \
        const double dtfActual_ = (actual);                                                                  \
        const double dtfExpected_ = (expected);                                                              \
        const double dtfTolerance_ = (tolerance);                                                            \
        QVERIFY2(std::abs(dtfActual_ - dtfExpected_) <= dtfTolerance_,                                       \
                 qPrintable(QStringLiteral("%1 = %2, expected %3 +- %4")                                     \
                                .arg(QString::fromLatin1(#actual))                                           \
                                .arg(dtfActual_, 0, 'g', 17)                                                 \
                                .arg(dtfExpected_, 0, 'g', 17)                                               \
                                .arg(dtfTolerance_, 0, 'g', 3)));                                            \
    } while (false)

namespace dtf::test {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kHalfSqrt3 = 0.86602540378443864676;

inline double degrees(double d) {
    return d * kPi / 180.0;
}

/// A controller that always asks for the same wheel speeds (m/s) and shows the same colour.
class FixedController final : public sim::RobotController {
public:
    explicit FixedController(sim::Colour led = sim::Colour::Off, double left = 0.0, double right = 0.0)
        : led_(led), left_(left), right_(right) {}

    void reset() override {}
    void step(const sim::ReferenceModel3&, dtf::base::RandomGenerator&, sim::Actuation& out) override {
        out.leftWheel = left_;
        out.rightWheel = right_;
        out.led = led_;
    }

private:
    sim::Colour led_;
    double left_;
    double right_;
};

/// Robot i stands still and shows colours[i] (off for robots beyond the list).
inline sim::ControllerFactory standStill(std::vector<sim::Colour> colours = {}) {
    return [colours = std::move(colours)](int i) {
        const auto k = static_cast<std::size_t>(i);
        return std::make_unique<FixedController>(k < colours.size() ? colours[k] : sim::Colour::Off);
    };
}

/// Every robot drives with the same wheel speeds.
inline sim::ControllerFactory drive(double left, double right, sim::Colour led = sim::Colour::Off) {
    return [=](int) { return std::make_unique<FixedController>(led, left, right); };
}

/// Settings for hand-placed robots: the given start poses, no noise at all, every camera blob kept.
inline sim::SimulationSettings placedRobots(std::vector<sim::Pose> poses,
                                            sim::NoiseModel noise = sim::NoiseModel::none()) {
    sim::SimulationSettings s;
    s.robotCount = static_cast<int>(poses.size());
    s.start = sim::StartDistribution::fixed(std::move(poses));
    s.noise = noise;
    s.keepCameraBlobs = true;
    return s;
}

inline sim::RobotBody body(sim::Vec2 position, double heading, sim::Colour led = sim::Colour::Off) {
    sim::RobotBody b;
    b.position = position;
    b.setHeading(heading);
    b.led = led;
    return b;
}

/// Every robot other than `self`, as the simulation hands them to the sensors.
inline std::vector<sim::Neighbour> neighboursOf(const std::vector<sim::RobotBody>& robots, int self) {
    std::vector<sim::Neighbour> out;
    const sim::Vec2 p = robots[static_cast<std::size_t>(self)].position;
    for (std::size_t j = 0; j < robots.size(); ++j) {
        if (static_cast<int>(j) == self) {
            continue;
        }
        const sim::Vec2 d = robots[j].position - p;
        out.push_back({static_cast<int>(j), d, d.length()});
    }
    return out;
}

} // namespace dtf::test

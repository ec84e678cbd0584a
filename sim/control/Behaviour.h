// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/RobotController.h"

#include <optional>
#include <string_view>

namespace dtf::sim {

/// The low-level behaviours of AutoMoDe, by their command-line ids (docs/model.md, "Behaviours"). 0-5 are
/// Chocolate's, 0, 1, 4, 5, 8, 9 TuttiFrutti's; 6 and 7 are unused.
enum class BehaviourType : int {
    Exploration = 0,
    Stop = 1,
    Phototaxis = 2,
    AntiPhototaxis = 3,
    Attraction = 4,
    Repulsion = 5,
    ColourFollowing = 8, ///< the reference's GoToColor
    ColourElusion = 9,   ///< the reference's GoAwayColor
};

std::optional<BehaviourType> behaviourTypeFromId(int id);
/// The paper's name: "exploration", "color-following", ...
std::string_view behaviourName(BehaviourType type);

/// One behaviour with its parameters. Only the parameters the type reads are set; the others keep their
/// defaults, so that two equal behaviours compare equal.
struct Behaviour {
    BehaviourType type = BehaviourType::Stop;
    int randomWalkSteps = 0;      ///< rwm, Exploration: longest random turn, steps, 1..100
    double attraction = 0.0;      ///< att, Attraction: alpha, 1..5
    double repulsion = 0.0;       ///< rep, Repulsion: alpha, 1..5
    double velocity = 0.0;        ///< vel, colour behaviours: gain of the colour term (1 in the grammar)
    Colour emitted = Colour::Off; ///< cle: the LED colour shown while active (off, yellow, magenta, cyan)
    Colour colour = Colour::Off;  ///< clr, colour behaviours: the colour followed or avoided (1..6)

    bool operator==(const Behaviour&) const = default;

    /// Whether the behaviour reads the camera (the colour behaviours).
    bool readsCamera() const {
        return type == BehaviourType::ColourFollowing || type == BehaviourType::ColourElusion;
    }
};

/// A behaviour at work in one robot: the parameters and the little state Exploration keeps.
class BehaviourRunner {
public:
    BehaviourRunner() = default;
    explicit BehaviourRunner(Behaviour b) : behaviour_(b) {}

    const Behaviour& behaviour() const { return behaviour_; }
    /// On (re-)entering the behaviour: Exploration starts again going straight.
    void reset();
    void step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out);

    /// Exploration's state, for tests: the spin steps left (0 when going straight).
    int turnStepsLeft() const { return turnStepsLeft_; }

private:
    Behaviour behaviour_;
    bool turning_ = false;
    bool turnLeft_ = false;
    int turnStepsLeft_ = 0;
};

/// The reference's mapping of a desired direction (robot frame) to wheel speeds: the faster wheel at
/// 12 cm/s, the other at cos(angle) of it, turning towards the side of the target; a target straight
/// behind spins on the spot; a zero vector stops.
void wheelsTowards(Vec2 direction, Actuation& out);

} // namespace dtf::sim

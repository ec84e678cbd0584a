// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/TuningSpace.h"
#include "sim/control/StateMachine.h"

#include <array>
#include <string>

namespace dtf::core {

/// AutoMoDe's machines of one module set as a tuning space (docs/model.md, "Parameter space"): the irace
/// parameter file that describes them, which `dtf fsm parameters` prints, read once into a TuningSpace,
/// and the mapping between that space's configurations and machines. The race samples and races
/// configurations of space(); toMachine() turns each into the machine it simulates.
class ParameterSpace {
public:
    /// TuttiFrutti (design): behaviours 0, 1, 4, 5, 8, 9 with LED colours, conditions 0-5 and 7.
    static const ParameterSpace& tuttiFrutti();
    /// Chocolate (the manual baseline): behaviours 0-5, conditions 0-5, no colours.
    static const ParameterSpace& chocolate();

    const std::string& name() const { return name_; }
    const TuningSpace& space() const { return space_; }
    /// The space in irace's parameter-file syntax (name, "switch ", type, domain, | condition).
    const std::string& iraceParameterFile() const { return text_; }

    /// The machine of a configuration of space() (throws std::invalid_argument for one outside it).
    sim::StateMachine toMachine(const Configuration& c) const;
    /// The configuration of a machine of this module set (throws std::invalid_argument for one outside it).
    Configuration fromMachine(const sim::StateMachine& m) const;

    ParameterSpace(const ParameterSpace&) = delete;
    ParameterSpace& operator=(const ParameterSpace&) = delete;

private:
    ParameterSpace(std::string name, std::string text);

    /// Where each of a machine's fields sits in a configuration (-1: not in this module set).
    struct TransitionSlots {
        int destination, condition, probability, threshold, steepness, invertedThreshold, invertedSteepness,
            colour;
    };
    struct StateSlots {
        int behaviour, randomWalk, attraction, repulsion, velocity, emitted, followed, transitions;
        std::array<TransitionSlots, sim::StateMachine::kMaxTransitions> transition;
    };

    std::string name_;
    std::string text_;
    TuningSpace space_;
    int numStates_ = -1;
    std::array<StateSlots, sim::StateMachine::kMaxStates> slots_{};
};

} // namespace dtf::core

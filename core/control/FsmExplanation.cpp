// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/FsmExplanation.h"

#include "core/control/StateName.h"

#include <cmath>
#include <sstream>

namespace dtf::core {

using sim::BehaviourType;
using sim::ConditionType;

namespace {
std::string colour(sim::Colour c) {
    return std::string(sim::colourName(c));
}

std::string behaviourInWords(const sim::Behaviour& b) {
    std::ostringstream s;
    switch (b.type) {
    case BehaviourType::Exploration:
        s << "exploration (random walk; turns away from obstacles for up to " << b.randomWalkSteps
          << " steps)";
        break;
    case BehaviourType::Stop:
        s << "stop";
        break;
    case BehaviourType::Phototaxis:
        s << "phototaxis (towards the light; there is none in these arenas)";
        break;
    case BehaviourType::AntiPhototaxis:
        s << "anti-phototaxis (away from the light; there is none in these arenas)";
        break;
    case BehaviourType::Attraction:
        s << "attraction to neighbours, alpha " << b.attraction;
        break;
    case BehaviourType::Repulsion:
        s << "repulsion from neighbours, alpha " << b.repulsion;
        break;
    case BehaviourType::ColourFollowing:
        s << "color-following of " << colour(b.colour);
        break;
    case BehaviourType::ColourElusion:
        s << "color-elusion of " << colour(b.colour);
        break;
    }
    if (b.readsCamera() && b.velocity != 1.0) {
        s << " (gain " << b.velocity << ")";
    }
    if (b.type != BehaviourType::Phototaxis && b.type != BehaviourType::AntiPhototaxis) {
        s << "; LEDs " << colour(b.emitted);
    }
    return s.str();
}

std::string conditionInWords(const sim::Condition& c) {
    std::ostringstream s;
    switch (c.type) {
    case ConditionType::BlackFloor:
        s << "on a black floor, with probability " << c.probability << " per step";
        break;
    case ConditionType::GrayFloor:
        s << "on a gray floor, with probability " << c.probability << " per step";
        break;
    case ConditionType::WhiteFloor:
        s << "on a white floor, with probability " << c.probability << " per step";
        break;
    case ConditionType::FixedProbability:
        s << "with probability " << c.probability << " per step";
        break;
    case ConditionType::ColourDetection:
        s << "when " << colour(c.colour) << " is seen, with probability " << c.probability << " per step";
        break;
    case ConditionType::NeighbourCount:
        s << "more likely the more neighbours are heard: probability 1 / (1 + exp(" << c.steepness << " ("
          << c.threshold << " - n))) for n neighbours this step, 1/2 at " << c.threshold;
        break;
    case ConditionType::InvertedNeighbourCount:
        s << "more likely the fewer neighbours are heard: probability 1 - 1 / (1 + exp(" << c.steepness
          << " (" << c.threshold << " - n))) for n neighbours this step, 1/2 at " << c.threshold;
        break;
    }
    return s.str();
}
} // namespace

std::string explainStateMachine(const sim::StateMachine& m) {
    std::ostringstream out;
    const std::size_t n = m.states.size();
    // States named as the diagram and the replay name them.
    const auto name = [](auto k) { return stateName(MachineRole::Only, static_cast<int>(k)); };
    out << n << (n == 1 ? " state" : " states") << "; every robot starts in " << name(0) << ".";
    if (n > 1) {
        out << " Each step the current state's transitions are tried in random order and the first that "
               "holds "
               "fires (none on the step a state is entered).";
    }
    out << "\n";
    for (std::size_t k = 0; k < n; ++k) {
        const sim::State& s = m.states[k];
        out << "State " << name(k) << ": " << behaviourInWords(s.behaviour) << ".\n";
        for (const sim::Transition& t : s.transitions) {
            out << "  -> " << name(t.destination) << " " << conditionInWords(t.condition) << ".\n";
        }
    }
    return out.str();
}

} // namespace dtf::core

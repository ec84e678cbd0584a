// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/arena/Colour.h"
#include "sim/robot/ReferenceModel3.h"

#include <functional>
#include <memory>

namespace dtf::sim {

/// What a controller asks of the robot for the next 100 ms.
struct Actuation {
    double leftWheel = 0.0;   ///< m/s, clamped to +-12 cm/s by the robot
    double rightWheel = 0.0;  ///< m/s
    Colour led = Colour::Off; ///< shown on all three RGB LEDs
};

/// The control software of one robot: reads RM3, writes wheel speeds and LED colour once per step.
///
/// Each robot owns its controller; all randomness comes from the simulation's generator.
class RobotController {
public:
    virtual ~RobotController() = default;
    /// Called before the first step of a run.
    virtual void reset() = 0;
    virtual void step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) = 0;
    /// A small number describing the controller's state (a PFSM's current state), for recordings.
    virtual int stateIndex() const { return 0; }
    /// Whether the next step() will read the camera (RM3's colour sums). The camera is the costliest
    /// sensor and has no noise, so the simulation skips it for robots that will not read it: the run is
    /// bit for bit the same. A controller that cannot tell keeps the default.
    virtual bool readsCameraNextStep() const { return true; }
};

/// Makes the controller of robot `robotIndex`.
using ControllerFactory = std::function<std::unique_ptr<RobotController>(int robotIndex)>;

} // namespace dtf::sim

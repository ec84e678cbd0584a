// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/StartDistribution.h"
#include "sim/arena/Arena.h"
#include "sim/control/RobotController.h"
#include "sim/physics/PhysicsWorld.h"
#include "sim/robot/NeighbourGrid.h"
#include "sim/robot/ReferenceModel3.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace dtf::sim {

/// The noise of the reference's mission files; NoiseModel::none() turns all of it off.
struct NoiseModel {
    double wheel = 0.05;     ///< sigma of the multiplicative Gaussian noise on each wheel speed
    double proximity = 0.05; ///< half-width of the uniform noise on each proximity reading
    double ground = 0.05;    ///< half-width of the uniform noise on each ground reading
    double rabLoss = RangeAndBearing::kDefaultLossProbability; ///< probability that a packet is lost

    static NoiseModel none() { return {0.0, 0.0, 0.0, 0.0}; }
};

struct SimulationSettings {
    int robotCount = 20;
    /// Control steps of 100 ms in a run (run() stops there): 1,200 for the paper's 120 s.
    int steps = 1200;
    std::uint64_t seed = 1;
    NoiseModel noise;
    PhysicsSettings physics;
    StartDistribution start;
    double rabRange = RangeAndBearing::kDefaultRange;
    /// Robot positions are captured after these numbers of steps (the ends of the sub-missions).
    std::vector<int> captureSteps = {600, 1200};
    /// Keep every camera blob in ReferenceModel3::blobs() (tests, views); the modules need only the sums.
    bool keepCameraBlobs = false;
    /// Measure the time spent in physics, sensors and control (a few clock reads per step).
    bool profile = false;
};

/// The robots' poses after a given number of steps.
struct Capture {
    int step = 0;
    std::vector<Pose> poses;
};

/// Seconds spent per phase, when SimulationSettings::profile is on.
struct StepProfile {
    double physics = 0.0;
    double sensors = 0.0; ///< all of the following
    double neighbours = 0.0;
    double proximity = 0.0;
    double ground = 0.0;
    double rangeAndBearing = 0.0;
    double camera = 0.0;
    double referenceModel = 0.0;
    double control = 0.0;
    int steps = 0;
};

class Simulation;

/// Told after every step (and once before the first), e.g. to record a run.
class SimulationObserver {
public:
    virtual ~SimulationObserver() = default;
    virtual void observe(const Simulation& simulation) = 0;
};

/// One run of a swarm in an arena: 100-ms control steps of sensing (RM3), control and physics.
///
/// Everything random is drawn from one generator seeded by SimulationSettings::seed, in a fixed order
/// (placement, then each step: sensors robot by robot, controllers robot by robot, wheel noise), so a
/// seed gives the same run to the last bit. No globals: simulations on different threads are independent.
class Simulation {
public:
    static constexpr double kControlStep = 0.1;

    /// Places the robots from settings.start; throws std::invalid_argument when they cannot be placed.
    Simulation(Arena arena, SimulationSettings settings, const ControllerFactory& controllers);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// Moves a robot by hand (tests, set-ups); only before or between steps.
    void setPose(int robot, Pose pose);
    void setObserver(SimulationObserver* observer);

    /// One control step.
    void step();
    /// Steps until settings.steps are done.
    void run();

    int stepsDone() const { return steps_; }
    double time() const { return steps_ * kControlStep; }
    int robotCount() const { return static_cast<int>(robots_.size()); }
    const SimulationSettings& settings() const { return settings_; }
    const Arena& arena() const { return arena_; }

    const RobotBody& robot(int i) const { return robots_[static_cast<std::size_t>(i)]; }
    std::span<const RobotBody> robots() const { return robots_; }
    std::vector<Pose> poses() const;
    const ReferenceModel3& referenceModel(int i) const { return rm3_[static_cast<std::size_t>(i)]; }
    const RobotController& controller(int i) const { return *controllers_[static_cast<std::size_t>(i)]; }
    /// The wall blocks' colours during the last step (before the first: at time 0).
    std::span<const Colour> blockColours() const { return blockColours_; }
    const std::vector<Capture>& captures() const { return captures_; }
    const StepProfile& profile() const { return profile_; }
    const PhysicsWorld& physics() const { return physics_; }

    /// The wheel speeds (m/s, left and right per robot, after noise) of the last step.
    std::span<const double> appliedWheelSpeeds() const { return wheelSpeeds_; }
    /// The velocities (m/s world frame, rad/s) the wheels commanded in the last step, after noise; for
    /// replaying the physics alone.
    std::span<const Vec2> appliedVelocities() const { return velocities_; }
    std::span<const double> appliedAngularVelocities() const { return angularVelocities_; }

private:
    void updateNeighbours();
    void sense();
    void control();
    void move();
    void syncFromPhysics();

    Arena arena_;
    SimulationSettings settings_;
    base::RandomGenerator rng_;
    PhysicsWorld physics_;
    ProximitySensor proximity_;
    GroundSensor ground_;
    RangeAndBearing rab_;
    OmnidirectionalCamera camera_;
    NeighbourGrid neighbourGrid_;

    std::vector<RobotBody> robots_;
    std::vector<ReferenceModel3> rm3_;
    std::vector<std::unique_ptr<RobotController>> controllers_;
    std::vector<std::vector<Neighbour>> neighbours_;
    std::vector<Colour> blockColours_;
    std::vector<double> wheelSpeeds_; // left, right per robot
    std::vector<Vec2> velocities_;    // commanded linear velocity per robot for the next physics step
    std::vector<double> angularVelocities_;
    std::vector<Capture> captures_;
    StepProfile profile_;
    SimulationObserver* observer_ = nullptr;
    int steps_ = 0;
};

} // namespace dtf::sim

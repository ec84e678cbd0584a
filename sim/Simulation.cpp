// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Simulation.h"

#include <algorithm>
#include <chrono>

namespace dtf::sim {

namespace {
using Clock = std::chrono::steady_clock;

/// Adds the time since the previous lap to a profile field; does nothing (reads no clock) when off.
class PhaseTimer {
public:
    explicit PhaseTimer(bool on) : on_(on), last_(on ? Clock::now() : Clock::time_point{}) {}
    void lap(double& into) {
        if (on_) {
            const auto now = Clock::now();
            into += std::chrono::duration<double>(now - last_).count();
            last_ = now;
        }
    }

private:
    bool on_;
    Clock::time_point last_;
};
} // namespace

Simulation::Simulation(Arena arena, SimulationSettings settings, const ControllerFactory& controllers)
    : arena_(std::move(arena)), settings_(std::move(settings)), rng_(settings_.seed),
      physics_(arena_, std::max(settings_.robotCount, 0), epuck::kBodyRadius, settings_.physics),
      proximity_(settings_.noise.proximity), ground_(settings_.noise.ground),
      rab_(settings_.rabRange, settings_.noise.rabLoss),
      // Every sensor that looks at other robots takes its neighbours from one list per robot.
      neighbourGrid_(arena_.lowerCorner(), arena_.upperCorner(),
                     std::max({settings_.rabRange, OmnidirectionalCamera::kRobotReach + epuck::kBodyRadius,
                               ProximitySensor::kRobotReach})) {
    const int n = settings_.robotCount;
    const std::vector<Pose> start = settings_.start.draw(arena_, n, epuck::kBodyRadius, rng_);
    robots_.resize(static_cast<std::size_t>(n));
    rm3_.resize(static_cast<std::size_t>(n));
    neighbours_.resize(static_cast<std::size_t>(n));
    wheelSpeeds_.assign(static_cast<std::size_t>(2 * n), 0.0);
    velocities_.assign(static_cast<std::size_t>(n), Vec2{});
    angularVelocities_.assign(static_cast<std::size_t>(n), 0.0);
    for (auto& list : neighbours_) { // they grow on demand: n each would be n^2 memory
        list.reserve(static_cast<std::size_t>(std::min(n, 32)));
    }
    controllers_.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        controllers_.push_back(controllers(i));
        controllers_.back()->reset();
        setPose(i, start[static_cast<std::size_t>(i)]);
    }
    blockColours_.resize(arena_.blocks().size());
    arena_.schedule().coloursAt(0.0, blockColours_.data(), static_cast<int>(blockColours_.size()));
}

Simulation::~Simulation() = default;

void Simulation::setPose(int robot, Pose pose) {
    RobotBody& b = robots_[static_cast<std::size_t>(robot)];
    b.position = pose.position;
    b.setHeading(pose.heading);
    physics_.setPose(robot, pose.position, b.heading);
}

void Simulation::setObserver(SimulationObserver* observer) {
    observer_ = observer;
    if (observer_ != nullptr) {
        observer_->observe(*this);
    }
}

std::vector<Pose> Simulation::poses() const {
    std::vector<Pose> out;
    out.reserve(robots_.size());
    for (const RobotBody& b : robots_) {
        out.push_back({b.position, b.heading});
    }
    return out;
}

void Simulation::updateNeighbours() {
    neighbourGrid_.find(robots_, neighbours_);
}

void Simulation::sense() {
    const std::size_t n = robots_.size();
    PhaseTimer timer(settings_.profile);
    updateNeighbours();
    timer.lap(profile_.neighbours);
    for (std::size_t i = 0; i < n; ++i) {
        proximity_.read(robots_[i], neighbours_[i], arena_, rng_, rm3_[i].proximityInput());
    }
    timer.lap(profile_.proximity);
    for (std::size_t i = 0; i < n; ++i) {
        ground_.read(robots_[i], arena_, rng_, rm3_[i].groundInput());
    }
    timer.lap(profile_.ground);
    for (std::size_t i = 0; i < n; ++i) {
        rm3_[i].packetInput().clear();
        rab_.receive(robots_[i], neighbours_[i], rng_, rm3_[i].packetInput());
    }
    timer.lap(profile_.rangeAndBearing);
    for (std::size_t i = 0; i < n; ++i) {
        rm3_[i].blobInput().clear();
        if (settings_.keepCameraBlobs || controllers_[i]->readsCameraNextStep()) {
            camera_.capture(robots_[i], neighbours_[i], robots_, arena_, blockColours_, rm3_[i].cameraInput(),
                            settings_.keepCameraBlobs ? &rm3_[i].blobInput() : nullptr);
        } else {
            rm3_[i].cameraInput().clear();
        }
    }
    timer.lap(profile_.camera);
    for (std::size_t i = 0; i < n; ++i) {
        rm3_[i].process(steps_);
    }
    timer.lap(profile_.referenceModel);
}

void Simulation::control() {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
        Actuation a;
        controllers_[i]->step(rm3_[i], rng_, a);
        robots_[i].led = a.led;
        wheelSpeeds_[2 * i] = std::clamp(a.leftWheel, -epuck::kMaxWheelSpeed, epuck::kMaxWheelSpeed);
        wheelSpeeds_[2 * i + 1] = std::clamp(a.rightWheel, -epuck::kMaxWheelSpeed, epuck::kMaxWheelSpeed);
    }
}

void Simulation::move() {
    const double sigma = settings_.noise.wheel;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
        double& l = wheelSpeeds_[2 * i];
        double& r = wheelSpeeds_[2 * i + 1];
        if (sigma > 0.0) {
            l += l * sigma * rng_.normal();
            r += r * sigma * rng_.normal();
        }
        const RobotBody& b = robots_[i];
        velocities_[i] = Vec2{b.cosHeading, b.sinHeading} * (0.5 * (l + r));
        angularVelocities_[i] = (r - l) / epuck::kWheelDistance;
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
        physics_.setVelocity(static_cast<int>(i), velocities_[i], angularVelocities_[i]);
    }
    physics_.step(kControlStep);
}

void Simulation::syncFromPhysics() {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
        RobotBody& b = robots_[i];
        b.position = physics_.position(static_cast<int>(i));
        const Vec2 direction = physics_.headingDirection(static_cast<int>(i));
        b.setHeading(physics_.heading(static_cast<int>(i)), direction.x, direction.y);
    }
}

void Simulation::step() {
    arena_.schedule().coloursAt(time(), blockColours_.data(), static_cast<int>(blockColours_.size()));
    PhaseTimer timer(settings_.profile);
    sense();
    timer.lap(profile_.sensors);
    control();
    timer.lap(profile_.control);
    move();
    syncFromPhysics();
    timer.lap(profile_.physics);
    profile_.steps += settings_.profile;
    ++steps_;
    if (std::find(settings_.captureSteps.begin(), settings_.captureSteps.end(), steps_) !=
        settings_.captureSteps.end()) {
        captures_.push_back({steps_, poses()});
    }
    if (observer_ != nullptr) {
        observer_->observe(*this);
    }
}

void Simulation::run() {
    while (steps_ < settings_.steps) {
        step();
    }
}

} // namespace dtf::sim

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Simulation.h"

#include <algorithm>
#include <chrono>

namespace dtf::sim {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}
} // namespace

Simulation::Simulation(Arena arena, SimulationSettings settings, const ControllerFactory& controllers)
    : arena_(std::move(arena)), settings_(std::move(settings)), rng_(settings_.seed),
      physics_(arena_, std::max(settings_.robotCount, 0), epuck::kBodyRadius, settings_.physics),
      proximity_(settings_.noise.proximity), ground_(settings_.noise.ground),
      rab_(settings_.rabRange, settings_.noise.rabLoss) {
    const int n = settings_.robotCount;
    const std::vector<Pose> start = settings_.start.draw(arena_, n, epuck::kBodyRadius, rng_);
    robots_.resize(static_cast<std::size_t>(n));
    rm3_.resize(static_cast<std::size_t>(n));
    neighbours_.resize(static_cast<std::size_t>(n));
    wheelSpeeds_.assign(static_cast<std::size_t>(2 * n), 0.0);
    for (auto& list : neighbours_) {
        list.reserve(static_cast<std::size_t>(n));
    }
    proximityReadings_.resize(static_cast<std::size_t>(n));
    groundReadings_.resize(static_cast<std::size_t>(n));
    packets_.resize(static_cast<std::size_t>(n));
    cameraSummaries_.resize(static_cast<std::size_t>(n));
    blobs_.resize(static_cast<std::size_t>(n));
    controllers_.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        controllers_.push_back(controllers(i));
        controllers_.back()->reset();
        setPose(i, start[static_cast<std::size_t>(i)]);
    }
    neighbourReach_ = std::max({settings_.rabRange, OmnidirectionalCamera::kRobotReach + epuck::kBodyRadius,
                                ProximitySensor::kRobotReach});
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
    const std::size_t n = robots_.size();
    const double reach2 = neighbourReach_ * neighbourReach_;
    for (auto& list : neighbours_) {
        list.clear();
    }
    // All pairs: for the 20-100 robots of these arenas a flat loop beats any spatial index, and it keeps
    // every list in index order, so results never depend on container order.
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 pi = robots_[i].position;
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec2 d = robots_[j].position - pi;
            const double d2 = d.squaredLength();
            if (d2 <= reach2) {
                const double dist = std::sqrt(d2);
                neighbours_[i].push_back({static_cast<int>(j), d, dist});
                neighbours_[j].push_back({static_cast<int>(i), -d, dist});
            }
        }
    }
}

void Simulation::sense() {
    const std::size_t n = robots_.size();
    const bool timing = settings_.profile;
    auto t = timing ? Clock::now() : Clock::time_point{};
    auto lap = [&](double& into) {
        if (timing) {
            const auto now = Clock::now();
            into += seconds(t, now);
            t = now;
        }
    };
    updateNeighbours();
    lap(profile_.neighbours);
    for (std::size_t i = 0; i < n; ++i) {
        proximity_.read(robots_[i], neighbours_[i], arena_, rng_, proximityReadings_[i]);
    }
    lap(profile_.proximity);
    for (std::size_t i = 0; i < n; ++i) {
        ground_.read(robots_[i], arena_, rng_, groundReadings_[i]);
    }
    lap(profile_.ground);
    for (std::size_t i = 0; i < n; ++i) {
        packets_[i].clear();
        rab_.receive(robots_[i], neighbours_[i], rng_, packets_[i]);
    }
    lap(profile_.rangeAndBearing);
    for (std::size_t i = 0; i < n; ++i) {
        blobs_[i].clear();
        camera_.capture(robots_[i], neighbours_[i], robots_, arena_, blockColours_, cameraSummaries_[i],
                        settings_.keepCameraBlobs ? &blobs_[i] : nullptr);
    }
    lap(profile_.camera);
    for (std::size_t i = 0; i < n; ++i) {
        rm3_[i].update(steps_, proximityReadings_[i], groundReadings_[i], packets_[i], cameraSummaries_[i],
                       blobs_[i]);
    }
    lap(profile_.referenceModel);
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
        physics_.setWheelSpeeds(static_cast<int>(i), l, r, epuck::kWheelDistance);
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
    if (settings_.profile) {
        const auto t0 = Clock::now();
        sense();
        const auto t1 = Clock::now();
        control();
        const auto t2 = Clock::now();
        move();
        syncFromPhysics();
        const auto t3 = Clock::now();
        profile_.sensors += seconds(t0, t1);
        profile_.control += seconds(t1, t2);
        profile_.physics += seconds(t2, t3);
        ++profile_.steps;
    } else {
        sense();
        control();
        move();
        syncFromPhysics();
    }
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

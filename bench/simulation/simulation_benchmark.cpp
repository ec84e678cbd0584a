// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator benchmark: simulations per second on one core, the cost of bare Box2D stepping
// of the same bodies and the ratio, the split between physics, sensors and control, and the cost per
// robot-step for 1 to 100 robots. Prints CPU time beside wall time; ratios are measured within one run.
//
//   dtf_bench_simulation [--runs N]
#include "base/Median.h"
#include "bench/ThreadCpuTime.h"
#include "sim/Simulation.h"
#include "sim/control/RandomWalkController.h"
#include "sim/control/StateMachineController.h"
#include "sim/physics/PhysicsWorld.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace dtf::sim;
using dtf::base::median;

namespace {

struct Timing {
    double wall = 0.0;
    double cpu = 0.0;
};

using dtf::bench::threadCpuSeconds;

template <typename F>
Timing timed(F&& f) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuSeconds();
    f();
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(),
            threadCpuSeconds() - c0};
}

SimulationSettings settingsFor(int robots, std::uint64_t seed) {
    SimulationSettings s;
    s.robotCount = robots;
    s.seed = seed;
    s.steps = 1200;
    return s;
}

/// The velocities a full simulation applied, step by step, and its start poses: replaying them in a
/// bare PhysicsWorld makes Box2D do exactly the work it did inside the simulation.
struct PhysicsTrace {
    std::vector<Pose> start;
    std::vector<Vec2> velocities; // steps x robots
    std::vector<double> angular;
};

class TraceRecorder final : public SimulationObserver {
public:
    explicit TraceRecorder(PhysicsTrace& t) : trace_(t) {}
    void observe(const Simulation& s) override {
        if (s.stepsDone() == 0) {
            trace_.start = s.poses();
            return;
        }
        const auto v = s.appliedVelocities();
        const auto w = s.appliedAngularVelocities();
        trace_.velocities.insert(trace_.velocities.end(), v.begin(), v.end());
        trace_.angular.insert(trace_.angular.end(), w.begin(), w.end());
    }

private:
    PhysicsTrace& trace_;
};

void replayPhysics(const PhysicsTrace& trace, int robots, int steps) {
    const Arena arena = Arena::paperHexagon();
    PhysicsWorld world(arena, robots, epuck::kBodyRadius, PhysicsSettings{});
    for (int i = 0; i < robots; ++i) {
        world.setPose(i, trace.start[static_cast<std::size_t>(i)].position,
                      trace.start[static_cast<std::size_t>(i)].heading);
    }
    std::size_t at = 0;
    for (int k = 0; k < steps; ++k) {
        for (int i = 0; i < robots; ++i, ++at) {
            world.setVelocity(i, trace.velocities[at], trace.angular[at]);
        }
        world.step(Simulation::kControlStep);
    }
}

/// A 4-state TuttiFrutti machine that reads every sensor: exploration (proximity), attraction and
/// repulsion (range-and-bearing), color-following (camera); floor, neighbour-count and colour conditions.
StateMachine everySensorMachine() {
    const auto behaviour = [](BehaviourType t, Colour led) {
        Behaviour b;
        b.type = t;
        b.emitted = led;
        return b;
    };
    const auto when = [](int to, ConditionType t, double p) {
        Transition tr;
        tr.destination = to;
        tr.condition.type = t;
        tr.condition.probability = p;
        return tr;
    };
    StateMachine m;
    Behaviour explore = behaviour(BehaviourType::Exploration, Colour::Yellow);
    explore.randomWalkSteps = 30;
    Transition crowd = when(2, ConditionType::NeighbourCount, 0.0);
    crowd.condition.threshold = 3;
    crowd.condition.steepness = 2.0;
    m.states.push_back({explore, {when(1, ConditionType::BlackFloor, 0.5), crowd}});
    Behaviour attract = behaviour(BehaviourType::Attraction, Colour::Magenta);
    attract.attraction = 3.0;
    Transition green = when(3, ConditionType::ColourDetection, 0.3);
    green.condition.colour = Colour::Green;
    m.states.push_back({attract, {green, when(0, ConditionType::WhiteFloor, 0.2)}});
    Behaviour follow = behaviour(BehaviourType::ColourFollowing, Colour::Cyan);
    follow.velocity = 1.0;
    follow.colour = Colour::Green;
    Transition alone = when(3, ConditionType::InvertedNeighbourCount, 0.0);
    alone.condition.threshold = 2;
    alone.condition.steepness = 5.0;
    m.states.push_back({follow, {when(0, ConditionType::FixedProbability, 0.05), alone}});
    Behaviour repel = behaviour(BehaviourType::Repulsion, Colour::Yellow);
    repel.repulsion = 2.0;
    Transition blue = when(2, ConditionType::ColourDetection, 0.5);
    blue.condition.colour = Colour::Blue;
    m.states.push_back({repel, {when(0, ConditionType::GrayFloor, 0.1), blue}});
    return m;
}

/// The paper's hexagon with every length scaled by s (blocks of the same length, floor patches scaled).
Arena scaledHexagon(double s) {
    const Arena paper = Arena::paperHexagon();
    std::vector<Vec2> v;
    for (const Vec2& p : paper.vertices()) {
        v.push_back(p * s);
    }
    const double h = std::sqrt(3.0) / 2.0;
    std::vector<FloorPatch> patches;
    patches.push_back(FloorPatch::disc("white disc", {0.0, 0.0}, 0.65 * s, FloorPatch::kWhite));
    patches.push_back(FloorPatch::polygon("right triangle", {{0.5 * s, -h * s}, {s, 0.0}, {0.5 * s, h * s}},
                                          FloorPatch::kBlack));
    patches.push_back(FloorPatch::polygon("left triangle", {{-0.5 * s, h * s}, {-s, 0.0}, {-0.5 * s, -h * s}},
                                          FloorPatch::kBlack));
    const int perWall = std::max(1, static_cast<int>(std::lround(4.0 * s)));
    const int last = 6 * perWall - 1;
    return Arena(std::move(v), perWall, std::move(patches),
                 WallSchedule::redBlueSwitch({0, 1, last - 1, last}, 60.0));
}

struct ScalingRow {
    double cost = 0.0; // cost(100) / cost(20)
    double costCameraUnread = 0.0;
};

/// Prints cost per robot-step for 1 to 100 robots in arenaFor(n); returns the 100-robot ratios to 20.
/// The sizes are measured in turn within each repetition, so a slow spell of this shared machine
/// weighs on all of them alike.
template <typename ArenaFor>
ScalingRow scalingTable(ArenaFor arenaFor, int runs) {
    std::printf("robots  ms/run (wall)  ms/run (cpu)  ns per robot-step (cpu)   split per robot-step (ns): "
                "physics neighbours proximity ground rab camera rm3 control\n");
    const std::vector<int> counts = {1, 10, 20, 50, 100};
    std::vector<Arena> arenas;
    for (int n : counts) {
        arenas.push_back(arenaFor(n));
    }
    std::vector<std::vector<double>> w(counts.size()), c(counts.size());
    const int reps = std::max(3, runs / 3);
    for (int r = 0; r < reps; ++r) {
        for (std::size_t k = 0; k < counts.size(); ++k) {
            const int n = counts[k];
            const Timing t = timed([&] {
                Simulation sim(arenas[k], settingsFor(n, 3000 + static_cast<std::uint64_t>(r)),
                               RandomWalkController::factory());
                sim.run();
            });
            w[k].push_back(t.wall);
            c[k].push_back(t.cpu);
        }
    }
    // The ratio 100 / 20 from runs next to each other in time (20, 100, 20, the 100 against the mean of the
    // two), median over repetitions: a slow spell of the shared machine that falls on the long 100-robot
    // runs of the table would otherwise inflate it (medians of the table gave 5.5 to 6.3 on one build).
    const auto pairedRatio = [&](bool readsCamera) {
        const std::size_t k20 = 2, k100 = 4;
        std::vector<double> ratios;
        for (int r = 0; r < reps; ++r) {
            const auto cpu = [&](std::size_t k) {
                return timed([&] {
                           Simulation sim(arenas[k],
                                          settingsFor(counts[k], 4000 + static_cast<std::uint64_t>(r)),
                                          RandomWalkController::factory(20, readsCamera));
                           sim.run();
                       })
                    .cpu;
            };
            const double before = cpu(k20), hundred = cpu(k100), after = cpu(k20);
            ratios.push_back(hundred / (0.5 * (before + after)));
        }
        return median(ratios);
    };
    for (std::size_t k = 0; k < counts.size(); ++k) {
        const int n = counts[k];
        SimulationSettings ps = settingsFor(n, 3000);
        ps.profile = true;
        Simulation profiled(arenas[k], ps, RandomWalkController::factory());
        profiled.run();
        const StepProfile& p = profiled.profile();
        const double per = 1e9 / (1200.0 * n);
        const double mc = median(c[k]);
        std::printf("%6d  %13.2f  %12.2f  %23.1f   %7.0f %10.0f %9.0f %6.0f %3.0f %6.0f %3.0f %7.0f\n", n,
                    1e3 * median(w[k]), 1e3 * mc, 1e9 * mc / (n * 1200.0), p.physics * per,
                    p.neighbours * per, p.proximity * per, p.ground * per, p.rangeAndBearing * per,
                    p.camera * per, p.referenceModel * per, p.control * per);
    }
    return {pairedRatio(true), pairedRatio(false)};
}

/// Medians of full simulations of 20 robots with `controllers` and of the bare physics of the very same
/// runs (their velocities replayed), interleaved so that the machine's load weighs on both alike.
struct AgainstBare {
    double fullWall = 0.0, fullCpu = 0.0, bareWall = 0.0, bareCpu = 0.0;
};

AgainstBare againstBare(const Arena& arena, const ControllerFactory& controllers, int runs) {
    std::vector<double> fw, fc, bw, bc;
    for (int r = 0; r < runs; ++r) {
        PhysicsTrace trace;
        TraceRecorder recorder(trace);
        const Timing full = timed([&] {
            Simulation sim(arena, settingsFor(20, 1000 + static_cast<std::uint64_t>(r)), controllers);
            sim.run();
        });
        {
            Simulation sim(arena, settingsFor(20, 1000 + static_cast<std::uint64_t>(r)), controllers);
            sim.setObserver(&recorder);
            sim.run();
        }
        const Timing bare = timed([&] { replayPhysics(trace, 20, 1200); });
        fw.push_back(full.wall);
        fc.push_back(full.cpu);
        bw.push_back(bare.wall);
        bc.push_back(bare.cpu);
    }
    return {median(fw), median(fc), median(bw), median(bc)};
}

/// One line per target, "target: <what>: met (<value>)" or "NOT met", as every benchmark prints them.
void verdict(const char* what, bool met, const char* format, double value) {
    char v[32];
    std::snprintf(v, sizeof v, format, value);
    std::printf("target: %s: %s (%s)\n", what, met ? "met" : "NOT met", v);
}

} // namespace

int main(int argc, char** argv) {
    int runs = 21;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--runs") == 0) {
            runs = std::max(3, std::atoi(argv[i + 1]));
        }
    }
    const Arena arena = Arena::paperHexagon();

    std::printf("# DTF simulator benchmark: 20 e-pucks x 120 s (1,200 steps), all sensors, random-walk test "
                "controller, one thread\n");
    std::printf("# %d runs each, medians; wall and thread CPU time\n", runs);
    std::printf("# Box2D runs without its step timers in both (sim/physics/PhysicsWorld.cpp), as in every "
                "simulation\n\n");

    // 1. Full simulations and the bare physics of the same runs.
    const AgainstBare walk = againstBare(arena, RandomWalkController::factory(), runs);
    const double fw = walk.fullWall, fc = walk.fullCpu, bw = walk.bareWall, bc = walk.bareCpu;
    std::printf(
        "full simulation         : %8.2f ms wall %8.2f ms cpu per run  -> %6.1f simulations/s (cpu: %6.1f)\n",
        1e3 * fw, 1e3 * fc, 1.0 / fw, 1.0 / fc);
    std::printf("bare Box2D, same bodies : %8.2f ms wall %8.2f ms cpu per run\n", 1e3 * bw, 1e3 * bc);
    std::printf("ratio full / bare       : %8.2f wall %8.2f cpu\n", fw / bw, fc / bc);
    verdict("full / bare CPU <= 1.50", fc / bc <= 1.50, "%.2f", fc / bc);
    verdict("full simulation >= 50 simulations/s of CPU", 1.0 / fc >= 50.0, "%.1f", 1.0 / fc);
    std::printf("\n");

    // 1a. The same with a 4-state TuttiFrutti machine that uses every sensor, against its own bare physics.
    {
        const AgainstBare m = againstBare(arena, StateMachineController::factory(everySensorMachine()), runs);
        std::printf("4-state TuttiFrutti PFSM  : %8.2f ms wall %8.2f ms cpu per run  -> %6.1f simulations/s "
                    "(cpu: %6.1f), %.2f x its bare Box2D\n",
                    1e3 * m.fullWall, 1e3 * m.fullCpu, 1.0 / m.fullWall, 1.0 / m.fullCpu,
                    m.fullCpu / m.bareCpu);
        verdict("4-state PFSM >= 50 simulations/s of CPU", 1.0 / m.fullCpu >= 50.0, "%.1f", 1.0 / m.fullCpu);
        std::printf("\n");
    }

    // 1b. The same runs when the controller says it never reads the camera (the simulation then skips it).
    {
        std::vector<double> w, c;
        for (int r = 0; r < runs; ++r) {
            const Timing t = timed([&] {
                Simulation sim(arena, settingsFor(20, 1000 + static_cast<std::uint64_t>(r)),
                               RandomWalkController::factory(20, false));
                sim.run();
            });
            w.push_back(t.wall);
            c.push_back(t.cpu);
        }
        std::printf("camera skipped (unread)  : %8.2f ms wall %8.2f ms cpu per run  -> %6.1f simulations/s, "
                    "%.2f x bare\n\n",
                    1e3 * median(w), 1e3 * median(c), 1.0 / median(w), median(c) / bc);
    }

    // 2. Where the time goes.
    StepProfile total;
    for (int r = 0; r < runs; ++r) {
        SimulationSettings s = settingsFor(20, 2000 + static_cast<std::uint64_t>(r));
        s.profile = true;
        Simulation sim(arena, s, RandomWalkController::factory());
        sim.run();
        const StepProfile& p = sim.profile();
        total.physics += p.physics;
        total.sensors += p.sensors;
        total.control += p.control;
        total.neighbours += p.neighbours;
        total.proximity += p.proximity;
        total.ground += p.ground;
        total.rangeAndBearing += p.rangeAndBearing;
        total.camera += p.camera;
        total.referenceModel += p.referenceModel;
    }
    const double sum = total.physics + total.sensors + total.control;
    std::printf("time split (wall)       : physics %5.1f %%  sensors+RM3 %5.1f %%  control %5.1f %%\n\n",
                100 * total.physics / sum, 100 * total.sensors / sum, 100 * total.control / sum);
    const double perRobotStep = 1e9 / (runs * 1200.0 * 20.0);
    std::printf("per robot-step (ns)     : physics %.0f | neighbours %.0f  proximity %.0f  ground %.0f  "
                "range-and-bearing %.0f  camera %.0f  RM3 %.0f | control %.0f\n\n",
                total.physics * perRobotStep, total.neighbours * perRobotStep, total.proximity * perRobotStep,
                total.ground * perRobotStep, total.rangeAndBearing * perRobotStep,
                total.camera * perRobotStep, total.referenceModel * perRobotStep,
                total.control * perRobotStep);

    // 3. Scaling with the number of robots, in the paper's arena and at the paper's density.
    std::printf("scaling, paper arena (the density grows with the robot count):\n");
    const ScalingRow paper100 = scalingTable([&](int) { return arena; }, runs);
    std::printf("\nscaling at the paper's density (hexagon side scaled by sqrt(robots / 20)):\n");
    const ScalingRow dense100 = scalingTable([](int n) { return scaledHexagon(std::sqrt(n / 20.0)); }, runs);
    std::printf("\ncost(100) / cost(20) of runs side by side (20, 100, 20), medians:\n");
    std::printf("cost(100) / cost(20), constant density: %5.2f  (camera unread: %.2f)\n", dense100.cost,
                dense100.costCameraUnread);
    std::printf(
        "cost(100) / cost(20), paper arena     : %5.2f  (camera unread: %.2f): each robot has 5 x as many "
        "robots in sensor range\n",
        paper100.cost, paper100.costCameraUnread);
    verdict("cost(100) / cost(20) at constant density <= 6", dense100.cost <= 6.0, "%.2f", dense100.cost);
    return 0;
}

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/SimulateCommand.h"

#include "app/ControllerChoice.h"
#include "core/SimulationSummary.h"
#include "core/evaluation/MissionRun.h"
#include "core/mission/MissionFile.h"
#include "sim/Recording.h"
#include "sim/Simulation.h"
#include "sim/control/RandomWalkController.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace dtf::app {

namespace {
struct SimulateOptions {
    std::uint64_t seed = 1;
    double duration = 120.0;
    int robots = 20;
    std::string record;
    bool json = false;
    bool noNoise = false;
    ControllerChoice controller;
    std::string mission;
    bool durationGiven = false;
};

int runSimulate(const SimulateOptions& o) {
    // At least one 100-ms step: a shorter run would silently simulate nothing.
    if (!std::isfinite(o.duration) || o.duration < 0.5 * sim::Simulation::kControlStep || o.duration > 1e6) {
        std::cerr << "dtf simulate: --duration must be a number of seconds from 0.1 (one step) to 1e6, got "
                  << o.duration << "\n";
        return 2;
    }
    try {
        // A mission gives the arena, the start and (unless --duration is given) the length, and captures
        // the poses at the end of each sub-mission: its run of this seed, as every runner runs it (after its
        // lead-in, when it has one).
        std::optional<core::Mission> mission;
        std::optional<core::MissionRun> run;
        if (!o.mission.empty()) {
            try {
                mission = core::MissionFile::load(o.mission);
            } catch (const core::MissionFileError& e) {
                throw std::invalid_argument(std::string("--mission ") + e.what());
            }
            run.emplace(*mission);
        }
        sim::ControllerFactory controllers = sim::RandomWalkController::factory();
        if (o.controller.given()) {
            const core::ControllerDescription designed =
                o.controller.description(mission ? &*mission : nullptr, o.mission);
            controllers = run ? run->controller(designed).factory() : designed.factory();
        }
        // Open the recording first: a path that cannot be written fails before any work is done.
        std::optional<sim::RecordingWriter> recorder;
        if (!o.record.empty()) {
            recorder.emplace(o.record);
        }
        sim::SimulationSettings settings = run ? run->settings(o.seed) : sim::SimulationSettings{};
        settings.seed = o.seed;
        settings.robotCount = o.robots;
        if (!run || o.durationGiven) {
            settings.steps = static_cast<int>(std::lround(o.duration / sim::Simulation::kControlStep));
        }
        if (o.noNoise) {
            settings.noise = sim::NoiseModel::none();
        }
        const auto start = std::chrono::steady_clock::now();
        sim::Simulation simulation(run ? run->arena() : sim::Arena::paperHexagon(), settings, controllers);
        if (recorder) {
            simulation.setObserver(&*recorder);
        }
        simulation.run();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (recorder) {
            recorder->finish();
        }
        const core::SimulationSummary summary = core::SimulationSummary::of(simulation, wall);
        if (o.json) {
            std::cout << summary.json().dump(2) << "\n";
        } else {
            std::cout << summary.text();
            if (recorder) {
                std::cout << "recording written to " << o.record << "\n";
            }
        }
        return 0;
    } catch (const std::invalid_argument& e) {
        std::cerr << "dtf simulate: " << e.what() << "\n";
        return 2;
    } catch (const std::runtime_error& e) {
        std::cerr << "dtf simulate: " << e.what() << "\n";
        return 2;
    }
}
} // namespace

std::function<int()> addSimulateCommand(CLI::App& dtf) {
    auto options = std::make_shared<SimulateOptions>();
    CLI::App* cmd = dtf.add_subcommand(
        "simulate", "Run one simulation in the paper's arena and print the final positions: "
                    "of a finite-state machine (--fsm, --controller) or of the built-in "
                    "test controller (random walk with obstacle avoidance)");
    cmd->add_option("--seed", options->seed, "Random seed (a whole number); the same seed gives the same run")
        ->check(CLI::NonNegativeNumber) // a uint64 would silently wrap "-5"
        ->capture_default_str();
    cmd->add_option("--duration", options->duration,
                    "Simulated time in seconds (100-ms steps, rounded); default 120, or the mission's")
        ->capture_default_str()
        ->each([options](const std::string&) { options->durationGiven = true; });
    cmd->add_option("--robots", options->robots, "Number of e-pucks")->capture_default_str();
    cmd->add_option("--record", options->record,
                    "Write every step (poses, LEDs, controller states, wall colours) to this recording file");
    cmd->add_flag("--json", options->json, "Print the result as JSON");
    cmd->add_option("--mission", options->mission,
                    "Run in this mission's arena, from its start (after its lead-in, if it has one), for its "
                    "duration (a dtf-mission file)");
    auto* fsm = cmd->add_option("--fsm", options->controller.fsm,
                                "Run this AutoMoDe finite-state machine on every robot, e.g. "
                                "\"--nstates 1 --s0 0 --rwm0 50 --cle0 4\" (quoted, one argument)");
    auto* file =
        cmd->add_option(
               "--controller", options->controller.controllerFile,
               "Run the controller of this file (a dtf-controller JSON: a machine or a switched pair)")
            ->excludes(fsm);
    cmd->add_flag("--baseline", options->controller.baseline,
                  "Run the manual baseline of the --mission (missions/baseline/ next to it)")
        ->excludes(fsm)
        ->excludes(file);
    cmd->add_flag("--no-noise", options->noNoise, "Turn off sensor, actuator and communication noise");
    return [options]() -> int { return runSimulate(*options); };
}

} // namespace dtf::app

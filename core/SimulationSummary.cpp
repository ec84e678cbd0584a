// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/SimulationSummary.h"

#include "core/Version.h"

#include <cstdio>

namespace dtf::core {

SimulationSummary SimulationSummary::of(const sim::Simulation& simulation, double wallSeconds) {
    SimulationSummary s;
    s.seed = simulation.settings().seed;
    s.robotCount = simulation.robotCount();
    s.steps = simulation.stepsDone();
    s.wallSeconds = wallSeconds;
    s.captures = simulation.captures();
    if (s.captures.empty() || s.captures.back().step != s.steps) {
        s.captures.push_back({s.steps, simulation.poses()});
    }
    return s;
}

std::string SimulationSummary::text() const {
    std::string out;
    char line[160];
    std::snprintf(line, sizeof line, "simulated %d robots for %.1f s (seed %llu) in %.3f s\n", robotCount,
                  steps * sim::Simulation::kControlStep, static_cast<unsigned long long>(seed), wallSeconds);
    out += line;
    const sim::Capture& last = captures.back();
    std::snprintf(line, sizeof line,
                  "final poses at %.1f s:\n  robot        x (m)      y (m)  heading (rad)\n",
                  last.step * sim::Simulation::kControlStep);
    out += line;
    for (std::size_t i = 0; i < last.poses.size(); ++i) {
        const sim::Pose& p = last.poses[i];
        std::snprintf(line, sizeof line, "  %5zu  %11.6f %10.6f %14.6f\n", i, p.position.x, p.position.y,
                      p.heading);
        out += line;
    }
    return out;
}

nlohmann::json SimulationSummary::json() const {
    nlohmann::json captureList = nlohmann::json::array();
    for (const sim::Capture& c : captures) {
        nlohmann::json poses = nlohmann::json::array();
        for (const sim::Pose& p : c.poses) {
            poses.push_back({p.position.x, p.position.y, p.heading});
        }
        captureList.push_back(
            {{"step", c.step}, {"time", c.step * sim::Simulation::kControlStep}, {"poses", poses}});
    }
    return {{"format", "dtf-simulation"},
            {"version", "1.0"},
            {"generator", std::string("dtf ") + std::string(programVersion())},
            {"seed", seed},
            {"robots", robotCount},
            {"steps", steps},
            {"captures", captureList}};
}

} // namespace dtf::core

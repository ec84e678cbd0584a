// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/WallSchedule.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::bench {

/// One experiment a real design raced: the controller (an FSM string, as the race log wrote it), the
/// simulation seed, the length and the wall schedule of the mission it ran in. The arena is the paper's
/// hexagon and floor and the start the default uniform one, as in every bundled mission; only the schedule
/// differs (a DTF-2SO loop runs one sub-mission alone).
struct WorkloadExperiment {
    std::string design; ///< e.g. "mo-AB"
    int loop = 1;
    int iteration = 1;
    std::string fsm;
    std::uint64_t seed = 0;
    int steps = 1200;
    std::vector<sim::WallSchedule::Event> walls;
};

inline nlohmann::json workloadJson(const std::vector<WorkloadExperiment>& experiments,
                                   const std::string& description) {
    nlohmann::json list = nlohmann::json::array();
    for (const WorkloadExperiment& x : experiments) {
        nlohmann::json walls = nlohmann::json::array();
        for (const sim::WallSchedule::Event& e : x.walls) {
            walls.push_back({e.time, e.block, static_cast<int>(e.colour)});
        }
        list.push_back({{"design", x.design},
                        {"loop", x.loop},
                        {"iteration", x.iteration},
                        {"fsm", x.fsm},
                        {"seed", x.seed},
                        {"steps", x.steps},
                        {"walls", walls}});
    }
    return {{"format", "dtf-design-workload"},
            {"version", 1},
            {"description", description},
            {"experiments", list}};
}

/// Reads a workload file; throws std::runtime_error naming the file when it is not one.
inline std::vector<WorkloadExperiment> readWorkload(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error(path + ": cannot be read");
    }
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
    if (!j.is_object() || j.value("format", "") != "dtf-design-workload" || j.value("version", 0) != 1) {
        throw std::runtime_error(path + ": not a dtf-design-workload file of version 1");
    }
    std::vector<WorkloadExperiment> out;
    for (const nlohmann::json& e : j.at("experiments")) {
        WorkloadExperiment x;
        x.design = e.at("design").get<std::string>();
        x.loop = e.at("loop").get<int>();
        x.iteration = e.at("iteration").get<int>();
        x.fsm = e.at("fsm").get<std::string>();
        x.seed = e.at("seed").get<std::uint64_t>();
        x.steps = e.at("steps").get<int>();
        for (const nlohmann::json& w : e.at("walls")) {
            x.walls.push_back(
                {w.at(0).get<double>(), w.at(1).get<int>(), static_cast<sim::Colour>(w.at(2).get<int>())});
        }
        out.push_back(std::move(x));
    }
    return out;
}

} // namespace dtf::bench

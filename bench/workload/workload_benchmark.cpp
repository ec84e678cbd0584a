// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// dtf_bench_workload: what the experiments of real designs cost. The workload
// (design-workload.json beside this file) is a fixed sample of the experiments that seeded quick designs
// raced, taken from their race logs by `--extract`, so every later change is measured on the same work.
//
//   dtf_bench_workload [--workload FILE] [--limit N]
//       runs every experiment once unprofiled (its thread CPU time) and once profiled (the split per part
//       of the step and the crowding), and prints mean and median CPU per 120 s of simulated time, the
//       split, and the cost of the 10 % most crowded runs
//   dtf_bench_workload --extract OUT.json [--per-design N] DESIGN_FOLDER...
//       samples N experiments (default 75) evenly over each design's races, in race order
#include "base/AtomicFile.h"
#include "base/Median.h"
#include "bench/ThreadCpuTime.h"
#include "bench/workload/DesignWorkload.h"
#include "bench/workload/WorkloadRun.h"
#include "core/control/FsmString.h"
#include "core/design/RunFolder.h"
#include "core/mission/MissionFile.h"
#include "core/tuning/ExperimentLog.h"
#include "sim/control/StateMachineController.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <string>
#include <vector>

using namespace dtf;
namespace fs = std::filesystem;
using base::median;

namespace {

double mean(const std::vector<double>& v) {
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

/// The race experiments of one design folder, in race order: loop, iteration, log line.
std::vector<bench::WorkloadExperiment> designExperiments(const fs::path& folder) {
    const core::RunFolder run(folder.string());
    const core::DesignSettings settings = run.settings();
    const std::string method(core::methodKey(settings.method));
    if (method != "mo" && method != "2so") {
        throw std::runtime_error(folder.string() + ": method " + method +
                                 ": only mo and 2so designs (one simulation per experiment) are sampled");
    }
    const core::Mission mission = run.mission();
    if (mission.start.isFixed() || mission.start.region()) {
        throw std::runtime_error(folder.string() + ": the workload assumes the default uniform start");
    }
    const std::string name = method + "-" + mission.name;
    std::vector<bench::WorkloadExperiment> out;
    const int loops = method == "2so" ? static_cast<int>(mission.subMissions.size()) : 1;
    for (int loop = 1; loop <= loops; ++loop) {
        const core::Mission m = method == "2so" ? mission.alone(static_cast<std::size_t>(loop - 1)) : mission;
        for (int iteration = 1;; ++iteration) {
            const std::string log = run.raceLog(loop, iteration);
            if (!fs::exists(log)) {
                break;
            }
            const std::map<int, std::string> switches = core::ExperimentLog::readSwitches(log);
            for (const core::Experiment& e : core::ExperimentLog::read(log)) {
                bench::WorkloadExperiment x;
                x.design = name;
                x.loop = loop;
                x.iteration = iteration;
                x.fsm = core::formatFsmString(core::parseFsmString(switches.at(e.configuration)));
                x.seed = e.seed;
                x.steps = m.steps();
                x.walls = m.walls;
                out.push_back(std::move(x));
            }
        }
    }
    if (out.empty()) {
        throw std::runtime_error(folder.string() + ": no race log in races/");
    }
    // The workload's own arena must be the mission's: the first experiment, both ways, to the last bit.
    const bench::WorkloadExperiment& first = out.front();
    const core::Mission m = method == "2so" ? mission.alone(0) : mission;
    sim::SimulationSettings s;
    s.steps = first.steps;
    s.seed = first.seed;
    s.start = m.start;
    sim::Simulation direct(m.arena(), s,
                           sim::StateMachineController::factory(core::parseFsmString(first.fsm)));
    direct.run();
    sim::Arena arena = sim::Arena::paperHexagon();
    arena.setSchedule(sim::WallSchedule(first.walls));
    sim::Simulation replayed(arena, s, sim::StateMachineController::factory(core::parseFsmString(first.fsm)));
    replayed.run();
    for (int i = 0; i < direct.robotCount(); ++i) {
        if (direct.robot(i).position.x != replayed.robot(i).position.x ||
            direct.robot(i).position.y != replayed.robot(i).position.y) {
            throw std::runtime_error(folder.string() +
                                     ": the workload's arena does not reproduce the mission's run");
        }
    }
    return out;
}

int extract(const std::string& outPath, int perDesign, const std::vector<std::string>& folders) {
    std::vector<bench::WorkloadExperiment> sample;
    std::string description = "Race experiments sampled evenly (" + std::to_string(perDesign) +
                              " per design, in race order) from the race logs of:";
    for (const std::string& f : folders) {
        const std::vector<bench::WorkloadExperiment> all = designExperiments(f);
        const std::size_t n = all.size();
        const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(perDesign), n);
        for (std::size_t i = 0; i < k; ++i) {
            sample.push_back(all[(2 * i + 1) * n / (2 * k)]);
        }
        description += " " + all.front().design + " (seed " +
                       std::to_string(core::RunFolder(f).settings().seed) + ", " + std::to_string(n) +
                       " experiments)";
    }
    base::AtomicFile::writeAll(outPath, bench::workloadJson(sample, description).dump(1) + "\n");
    std::printf("wrote %zu experiments to %s\n", sample.size(), outPath.c_str());
    return 0;
}

struct Row {
    std::string label;
    double sim::StepProfile::*field;
};

int run(const std::string& path, int limit) {
    std::vector<bench::WorkloadExperiment> work = bench::readWorkload(path);
    if (limit > 0 && static_cast<std::size_t>(limit) < work.size()) {
        work.resize(static_cast<std::size_t>(limit));
    }
    const auto wallStart = std::chrono::steady_clock::now();
    const double cpuStart = bench::threadCpuSeconds();
    std::vector<double> cpu; // per 120 s of simulated time
    std::vector<bench::WorkloadRun> profiled;
    std::map<std::string, std::vector<double>> perDesign;
    for (const bench::WorkloadExperiment& x : work) {
        const double scale = 1200.0 / x.steps;
        const bench::WorkloadRun r = bench::runWorkloadExperiment(x, false);
        cpu.push_back(r.cpuSeconds * scale);
        perDesign[x.design].push_back(r.cpuSeconds * scale);
        profiled.push_back(bench::runWorkloadExperiment(x, true));
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    const double cpuAll = bench::threadCpuSeconds() - cpuStart;

    std::printf("# dtf_bench_workload: %zu experiments of real designs (%s)\n", work.size(), path.c_str());
    std::printf(
        "# the whole benchmark: %.1f s wall, %.1f s CPU (each experiment run twice: timed, then profiled)\n",
        wall, cpuAll);
    std::printf("\nCPU per 120 s of simulated time (a 60-s DTF-2SO experiment counts twice):\n");
    std::printf("  mean   %7.2f ms\n  median %7.2f ms\n", 1e3 * mean(cpu), 1e3 * median(cpu));
    std::printf("\n  %-10s %6s %9s %9s\n", "design", "runs", "mean ms", "median ms");
    for (const auto& [design, v] : perDesign) {
        std::printf("  %-10s %6zu %9.2f %9.2f\n", design.c_str(), v.size(), 1e3 * mean(v), 1e3 * median(v));
    }

    const std::vector<Row> rows = {{"physics", &sim::StepProfile::physics},
                                   {"neighbours", &sim::StepProfile::neighbours},
                                   {"proximity", &sim::StepProfile::proximity},
                                   {"ground", &sim::StepProfile::ground},
                                   {"range-and-bearing", &sim::StepProfile::rangeAndBearing},
                                   {"camera", &sim::StepProfile::camera},
                                   {"RM3", &sim::StepProfile::referenceModel},
                                   {"control", &sim::StepProfile::control}};
    // The 10 % most crowded runs, by close pairs per step.
    std::vector<std::size_t> order(work.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return profiled[a].crowding > profiled[b].crowding; });
    const std::size_t top = std::max<std::size_t>(1, work.size() / 10);
    const auto split = [&](const std::vector<std::size_t>& which, const char* title) {
        double total = 0.0, cpuMean = 0.0, crowd = 0.0;
        std::vector<double> parts(rows.size(), 0.0);
        for (std::size_t i : which) {
            const double scale = 1200.0 / work[i].steps / static_cast<double>(which.size());
            for (std::size_t r = 0; r < rows.size(); ++r) {
                parts[r] += profiled[i].profile.*(rows[r].field) * scale;
            }
            cpuMean += cpu[i] / static_cast<double>(which.size());
            crowd += profiled[i].crowding / static_cast<double>(which.size());
        }
        for (double p : parts) {
            total += p;
        }
        std::printf("\n%s: %zu runs, %.2f ms CPU per 120 s (unprofiled), %.1f close pairs per step\n", title,
                    which.size(), 1e3 * cpuMean, crowd);
        std::printf("  %-18s %9s %7s\n", "part (profiled)", "ms/120 s", "share");
        for (std::size_t r = 0; r < rows.size(); ++r) {
            std::printf("  %-18s %9.2f %6.1f %%\n", rows[r].label.c_str(), 1e3 * parts[r],
                        100.0 * parts[r] / total);
        }
    };
    split(order, "all runs");
    split(std::vector<std::size_t>(order.begin(), order.begin() + static_cast<long>(top)),
          "the 10 % most crowded");
    const double target = 0.010;
    std::printf("\ntarget: mean CPU per 120-s experiment <= %.0f ms: %s (%.2f ms)\n", 1e3 * target,
                mean(cpu) <= target ? "met" : "NOT met", 1e3 * mean(cpu));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        std::string workload = DTF_WORKLOAD_FILE, extractTo;
        int perDesign = 75, limit = 0;
        std::vector<std::string> folders;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            const auto value = [&]() -> std::string {
                if (i + 1 >= argc) {
                    throw std::runtime_error(a + ": needs a value");
                }
                return argv[++i];
            };
            if (a == "--workload") {
                workload = value();
            } else if (a == "--extract") {
                extractTo = value();
            } else if (a == "--per-design") {
                perDesign = std::stoi(value());
            } else if (a == "--limit") {
                limit = std::stoi(value());
            } else if (!a.empty() && a[0] != '-') {
                folders.push_back(a);
            } else {
                throw std::runtime_error(a + ": unknown option");
            }
        }
        if (!extractTo.empty()) {
            return extract(extractTo, perDesign, folders);
        }
        return run(workload, limit);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dtf_bench_workload: %s\n", e.what());
        return 2;
    }
}

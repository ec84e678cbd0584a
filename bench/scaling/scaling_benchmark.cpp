// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Design time at scale, from the shapes of real designs (bench/scaling/README.md):
//
//   dtf_bench_scaling record --out DIR [experiment options]   each design of the experiment run alone
//                                                              through a recording pool: DIR/<name>.json
//   dtf_bench_scaling model --slots 1,2 [--job-overhead-us X] [--measured S,...] TRACE...
//                                                              the designs side by side on N slots
//   dtf_bench_scaling project --paper TRACE --smoke TRACE...   the paper's protocol and one paper design
//                                                              on 2 to 1024 slots
#include "base/Duration.h"
#include "bench/scaling/DesignTrace.h"
#include "bench/scaling/RecordingPool.h"
#include "bench/scaling/SlotModel.h"
#include "core/experiment/ExperimentProtocol.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

using namespace dtf;

namespace {

struct RecordOptions {
    std::string out, protocol = "smoke", missionsDir = "missions";
    std::vector<std::string> missions{"AB"}, methods{"mo"};
    int designs = 1, threads = 2, iterations = 0;
    long long budget = 0;
};

int record(const RecordOptions& o) {
    std::optional<core::ProtocolPreset> p = core::ProtocolPreset::named(o.protocol);
    if (!p) {
        std::cerr << "record: unknown protocol " << o.protocol << "\n";
        return 2;
    }
    p->missions = o.missions;
    p->designs = o.designs;
    p->methods.clear();
    for (const std::string& m : o.methods) {
        p->methods.push_back(*core::methodFromKey(m));
    }
    if (o.budget > 0) {
        p->budget.experimentsPerRace = o.budget;
    }
    if (o.iterations > 0) {
        p->budget.iterations = o.iterations;
    }
    std::filesystem::create_directories(o.out);
    const std::string work = o.out + "/runs";
    std::filesystem::remove_all(work);
    core::ExperimentProtocol protocol(*p, o.missionsDir, work);
    bench::RecordingPool pool(o.threads);
    protocol.setPool(&pool);
    protocol.setMaxDesigns(1); // one at a time, so that each batch is the open design's
    std::string name;
    const auto cut = [&] {
        if (!name.empty()) {
            const bench::DesignTrace t = pool.cut(name);
            t.save(o.out + "/" + name + ".json");
            std::printf("%-22s %6zu batches %8lld jobs  %9.1f s simulating  %7.1f s own work\n", name.c_str(),
                        t.batches.size(), t.jobCount(), t.jobSeconds(), t.gapSeconds());
        }
    };
    protocol.onDesignStart([&](const core::ExperimentEntry& e, int, int) {
        cut();
        name = e.mission + "-" + std::string(core::methodKey(e.method)) + "-" + std::to_string(e.design);
    });
    protocol.run();
    cut();
    std::filesystem::remove_all(work);
    return 0;
}

std::vector<bench::DesignTrace> loadAll(const std::vector<std::string>& files) {
    std::vector<bench::DesignTrace> traces;
    for (const std::string& f : files) {
        traces.push_back(bench::DesignTrace::load(f));
    }
    return traces;
}

struct ModelOptions {
    std::vector<int> slots{1, 2};
    double overheadUs = 0.0, dispatchUs = 0.0;
    std::vector<double> measured;
    std::vector<std::string> traces;
    int maxOpen = 0;
};

int model(const ModelOptions& o) {
    const std::vector<bench::DesignTrace> traces = loadAll(o.traces);
    std::vector<const bench::DesignTrace*> designs;
    double simulating = 0.0;
    for (const bench::DesignTrace& t : traces) {
        designs.push_back(&t);
        simulating += t.jobSeconds();
    }
    std::printf("%zu designs, %.1f s of simulation, %.1f s of their own work\n", designs.size(), simulating,
                [&] {
                    double g = 0;
                    for (const auto& t : traces) {
                        g += t.gapSeconds();
                    }
                    return g;
                }());
    for (std::size_t k = 0; k < o.slots.size(); ++k) {
        bench::SlotModel m;
        m.slots = o.slots[k];
        m.maxOpen = o.maxOpen;
        m.jobOverhead = 1e-6 * o.overheadUs;
        m.dispatchSeconds = 1e-6 * o.dispatchUs;
        const bench::SlotModel::Outcome r = m.run(designs);
        std::printf("model: %4d slots: %8.1f s wall, %5.1f %% of slot time simulating", m.slots,
                    r.wallSeconds, 100.0 * r.efficiency(m.slots));
        if (k < o.measured.size() && o.measured[k] > 0.0) {
            std::printf("; measured %8.1f s: error %+.1f %%", o.measured[k],
                        100.0 * (r.wallSeconds - o.measured[k]) / o.measured[k]);
        }
        std::printf("\n");
    }
    return 0;
}

/// The paper's design of one race iteration's trace (estimate, race, estimate, score) stretched to its
/// 15 iterations: the first estimate, then 15 times the race and its estimate, then the score; a DTF-2SO
/// design has that twice (one per sub-mission), its simulations `scale` times as long.
bench::DesignTrace paperDesign(const bench::DesignTrace& one, int iterations, int loops, double scale,
                               const std::string& name) {
    bench::DesignTrace d;
    d.name = name;
    d.tail = one.tail;
    const std::size_t n = one.batches.size();
    const auto scaled = [scale](bench::DesignTrace::Batch b) {
        for (float& j : b.jobs) {
            j = static_cast<float>(j * scale);
        }
        return b;
    };
    for (int loop = 0; loop < loops; ++loop) {
        d.batches.push_back(scaled(one.batches[0]));
        for (int i = 0; i < iterations; ++i) {
            for (std::size_t k = 1; k + 1 < n; ++k) {
                d.batches.push_back(scaled(one.batches[k]));
            }
        }
    }
    d.batches.push_back(scaled(one.batches[n - 1]));
    return d;
}

struct ProjectOptions {
    std::string paper;
    std::vector<std::string> smoke;
    double overheadUs = 0.0, dispatchUs = 0.0;
    int iterations = 15;
    int designs = 10;
    int missions = 12;
};

int project(const ProjectOptions& o) {
    const bench::DesignTrace one = bench::DesignTrace::load(o.paper);
    // The cost of a DTF-2SO or DTF-2SO-seq simulation against a DTF-MO one, from designs of the same
    // missions and seeds at the smoke budget.
    std::map<std::string, std::pair<double, long long>> perMethod;
    for (const bench::DesignTrace& t : loadAll(o.smoke)) {
        const std::size_t a = t.name.find('-'), b = t.name.rfind('-');
        auto& [seconds, jobs] = perMethod[t.name.substr(a + 1, b - a - 1)];
        seconds += t.jobSeconds();
        jobs += t.jobCount();
    }
    const auto mean = [&](const std::string& m) {
        const auto it = perMethod.find(m);
        return it == perMethod.end() || it->second.second == 0 ? 0.0 : it->second.first / it->second.second;
    };
    const double mo = mean("mo");
    const double twoSo = mo > 0 ? mean("2so") / mo : 0.5, seq = mo > 0 ? mean("2so-seq") / mo : 0.5;
    std::printf("recorded: %s, one race iteration of the paper's budget: %zu batches, %lld simulations, "
                "%.0f s of simulation (%.1f ms each), %.0f s of its own work\n",
                one.name.c_str(), one.batches.size(), one.jobCount(), one.jobSeconds(),
                1e3 * one.jobSeconds() / static_cast<double>(one.jobCount()), one.gapSeconds());
    std::printf("simulation cost against DTF-MO's (smoke designs of the same missions): DTF-2SO %.2f, "
                "DTF-2SO-seq %.2f\n",
                twoSo, seq);
    const bench::DesignTrace mos = paperDesign(one, o.iterations, 1, 1.0, "paper-mo");
    const bench::DesignTrace twos = paperDesign(one, o.iterations, 2, twoSo, "paper-2so");
    const bench::DesignTrace seqs = paperDesign(one, o.iterations, 2, seq, "paper-2so-seq");
    const auto modelOn = [&o](int slots) { // the slots with MPI's costs per job
        bench::SlotModel m;
        m.slots = slots;
        m.jobOverhead = 1e-6 * o.overheadUs;
        m.dispatchSeconds = 1e-6 * o.dispatchUs;
        return m;
    };
    std::printf("\none paper-budget DTF-MO design (%lld simulations, %.1f h of simulation):\n",
                mos.jobCount(), mos.jobSeconds() / 3600.0);
    std::vector<const bench::DesignTrace*> alone{&mos};
    for (const int slots : {2, 16, 64, 256}) {
        const auto r = modelOn(slots).run(alone);
        std::printf("  %4d slots: %8s wall, %5.1f %% efficiency\n", slots,
                    base::formatDuration(r.wallSeconds).c_str(), 100.0 * r.efficiency(slots));
    }
    // Batch sizes bound what one design can use: the share of its simulations in batches smaller than N.
    std::printf("  what limits it: the share of its simulations in batches smaller than N slots:");
    for (const int slots : {16, 64, 256}) {
        long long small = 0;
        for (const auto& b : mos.batches) {
            if (static_cast<int>(b.jobs.size()) < slots) {
                small += static_cast<long long>(b.jobs.size());
            }
        }
        std::printf(" %d: %.0f %%", slots,
                    100.0 * static_cast<double>(small) / static_cast<double>(mos.jobCount()));
    }
    std::printf("; its own work between batches: %.0f s\n", mos.gapSeconds());
    std::vector<const bench::DesignTrace*> protocol;
    for (int d = 0; d < o.designs; ++d) {
        for (int m = 0; m < o.missions; ++m) {
            protocol.insert(protocol.end(), {&mos, &twos, &seqs});
        }
    }
    double total = 0.0;
    for (const auto* t : protocol) {
        total += t->jobSeconds();
    }
    std::printf(
        "\nthe paper's protocol, %d missions x %d designs x DTF-MO, DTF-2SO, DTF-2SO-seq (%zu designs, "
        "%.0f h of simulation), side by side:\n",
        o.missions, o.designs, protocol.size(), total / 3600.0);
    for (const int slots : {16, 64, 256, 1024}) {
        const auto r = modelOn(slots).run(protocol);
        std::printf("  %4d slots: %8s wall, %5.1f %% efficiency, rank 0's dispatcher %3.0f %% busy\n", slots,
                    base::formatDuration(r.wallSeconds).c_str(), 100.0 * r.efficiency(slots),
                    100.0 * r.dispatcherSeconds / r.wallSeconds);
        if (slots == 256) {
            std::printf("target: paper protocol on 256 slots within 24 h: %s (%.1f h)\n",
                        r.wallSeconds <= 24 * 3600.0 ? "met" : "NOT met", r.wallSeconds / 3600.0);
            std::printf("target: paper protocol on 256 slots at least 90 %% efficient: %s (%.1f %%)\n",
                        r.efficiency(slots) >= 0.9 ? "met" : "NOT met", 100.0 * r.efficiency(slots));
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Design time at scale, from the shapes of real designs"};
    app.require_subcommand(1);
    RecordOptions r;
    CLI::App* rec =
        app.add_subcommand("record", "Run an experiment's designs alone, recording each one's shape");
    rec->add_option("--out", r.out)->required();
    rec->add_option("--protocol", r.protocol);
    rec->add_option("--missions", r.missions)->delimiter(',');
    rec->add_option("--methods", r.methods)->delimiter(',');
    rec->add_option("--designs", r.designs);
    rec->add_option("--budget", r.budget);
    rec->add_option("--iterations", r.iterations);
    rec->add_option("--threads", r.threads);
    rec->add_option("--missions-dir", r.missionsDir);
    ModelOptions m;
    CLI::App* mod = app.add_subcommand("model", "The traced designs side by side on N slots");
    mod->add_option("--slots", m.slots)->delimiter(',');
    mod->add_option("--job-overhead-us", m.overheadUs, "a worker rank's own time per job (MPI)");
    mod->add_option("--dispatch-us", m.dispatchUs, "rank 0's time per job (MPI)");
    mod->add_option("--measured", m.measured, "measured wall seconds, one per --slots")->delimiter(',');
    mod->add_option("--max-open", m.maxOpen);
    mod->add_option("traces", m.traces)->required();
    ProjectOptions p;
    CLI::App* pro = app.add_subcommand("project", "The paper's protocol and one paper design on many slots");
    pro->add_option("--paper", p.paper)->required();
    pro->add_option("--smoke", p.smoke)->delimiter(',');
    pro->add_option("--job-overhead-us", p.overheadUs, "a worker rank's own time per job (MPI)");
    pro->add_option("--dispatch-us", p.dispatchUs, "rank 0's time per job (MPI)");
    CLI11_PARSE(app, argc, argv);
    try {
        if (*rec) {
            return record(r);
        }
        if (*mod) {
            return model(m);
        }
        return project(p);
    } catch (const std::exception& e) {
        std::cerr << "dtf_bench_scaling: " << e.what() << "\n";
        return 1;
    }
}

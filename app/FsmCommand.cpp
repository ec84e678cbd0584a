// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/FsmCommand.h"

#include "core/control/FsmExplanation.h"
#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/design/RaceDesigner.h"
#include "core/tuning/SamplingModel.h"

#include <iostream>
#include <memory>

namespace dtf::app {

namespace {
struct FsmOptions {
    std::string fsm;
    std::vector<std::string> tokens; // AutoMoDe style, after "--": dtf fsm explain -- --nstates 1 ...
    std::uint64_t seed = 1;
    std::string modules = "tuttifrutti";
    int count = 1;
};

const core::ParameterSpace& spaceOf(const std::string& modules) {
    return modules == "chocolate" ? core::ParameterSpace::chocolate() : core::ParameterSpace::tuttiFrutti();
}

int explain(const FsmOptions& o) {
    std::string text = o.fsm;
    for (const std::string& t : o.tokens) {
        text += (text.empty() ? "" : " ") + t;
    }
    if (text.empty()) {
        std::cerr << "dtf fsm explain: give the machine, e.g. dtf fsm explain \"--nstates 1 --s0 1\"\n";
        return 2;
    }
    try {
        const sim::StateMachine m = core::parseFsmString(text);
        std::cout << core::explainStateMachine(m);
        std::cout << "Canonical string: " << core::formatFsmString(m) << "\n";
        return 0;
    } catch (const core::FsmStringError& e) {
        std::cerr << "dtf fsm explain: " << e.what() << "\n";
        return 2;
    }
}

int random(const FsmOptions& o) {
    // As the designs' races draw their first configurations, reals to the races' 2 decimals.
    const core::ParameterSpace& machines = spaceOf(o.modules);
    const int digits = core::RaceDesigner::scenarioFor(core::RaceDesigner::Objective::WeightedSum).digits;
    base::RandomGenerator rng(o.seed);
    for (int i = 0; i < o.count; ++i) {
        std::cout << core::formatFsmString(
                         machines.toMachine(core::sampleUniform(machines.space(), rng, digits)))
                  << "\n";
    }
    return 0;
}
} // namespace

std::vector<std::string> protectFsmArguments(int argc, char** argv) {
    std::vector<std::string> out;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        const bool isFsmString = a.starts_with("--nstates") && a.find_first_of(" \t") != std::string::npos;
        if (a == "--fsm" && i + 1 < argc && std::string(argv[i + 1]).starts_with("--")) {
            out.push_back("--fsm=" + std::string(argv[++i]));
        } else if (isFsmString && (out.empty() || out.back() != "--")) {
            out.push_back("--fsm=" + a);
        } else {
            out.push_back(a);
        }
    }
    return out;
}

std::function<int()> addFsmCommand(CLI::App& dtf) {
    auto o = std::make_shared<FsmOptions>();
    CLI::App* fsm = dtf.add_subcommand("fsm", "Read, explain and draw AutoMoDe finite-state machines");
    fsm->require_subcommand(1);

    CLI::App* ex = fsm->add_subcommand("explain", "Print a machine in words, and its canonical string");
    ex->add_option("--fsm", o->fsm, "The machine as one quoted string (the option name may be left out)");
    ex->add_option("tokens", o->tokens, "Or the machine's tokens after \"--\", as AutoMoDe takes them");

    CLI::App* rnd = fsm->add_subcommand("random", "Print random valid machines of a module set");
    rnd->add_option("--seed", o->seed, "Random seed")->check(CLI::NonNegativeNumber)->capture_default_str();
    rnd->add_option("--modules", o->modules, "Module set")
        ->check(CLI::IsMember({"tuttifrutti", "chocolate"}))
        ->capture_default_str();
    rnd->add_option("--count", o->count, "How many")->check(CLI::Range(1, 1000000))->capture_default_str();

    CLI::App* par = fsm->add_subcommand("parameters", "Print a module set's parameter space as an irace "
                                                      "parameter file");
    par->add_option("--modules", o->modules, "Module set")
        ->check(CLI::IsMember({"tuttifrutti", "chocolate"}))
        ->capture_default_str();

    return [o, ex, rnd, par]() -> int {
        if (ex->parsed()) {
            return explain(*o);
        }
        if (rnd->parsed()) {
            return random(*o);
        }
        if (par->parsed()) {
            std::cout << spaceOf(o->modules).iraceParameterFile();
            return 0;
        }
        return 2;
    };
}

} // namespace dtf::app

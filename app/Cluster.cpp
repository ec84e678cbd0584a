// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/Cluster.h"

#ifdef DTF_HAVE_MPI
#include "core/mpi/MpiMessage.h"
#include "core/mpi/MpiSimulationPool.h"
#endif

#include <stdexcept>

namespace dtf::app {

namespace {
Cluster* gCurrent = nullptr;
}

#ifdef DTF_HAVE_MPI
struct Cluster::State {
    core::MpiSession session;
    std::unique_ptr<core::MpiSimulationPool> pool;
    std::function<bool()> interrupted;
    bool refused = false; // the workers refused the greeting (or it them): they have been told to stop
    State(int& argc, char**& argv) : session(argc, argv) {}
};

Cluster::Cluster(int& argc, char**& argv) : state_(std::make_unique<State>(argc, argv)) {
    gCurrent = this;
}

Cluster::~Cluster() {
    if (state_->session.active() && state_->session.rank() == 0 && state_->session.size() > 1 &&
        !state_->pool && !state_->refused) {
        pool(1); // the workers wait to be configured before they can be told to stop
    }
    state_->pool.reset();
    gCurrent = nullptr;
}

bool Cluster::isWorker() const {
    return state_->session.active() && state_->session.rank() > 0;
}

int Cluster::serve() {
    return state_->session.serve();
}

core::SimulationPool* Cluster::pool(int threadsPerRank) {
    if (!state_->session.active() || state_->session.size() < 2 || state_->session.rank() != 0) {
        return nullptr;
    }
    if (state_->refused) {
        throw std::runtime_error("the MPI worker ranks were told to stop: they run another build of dtf");
    }
    if (!state_->pool) {
        try {
            state_->pool = std::make_unique<core::MpiSimulationPool>(state_->session, threadsPerRank);
        } catch (const core::MpiMessageError&) {
            state_->refused = true;
            throw;
        }
    }
    state_->pool->setInterruption(state_->interrupted);
    return state_->pool.get();
}

void Cluster::setInterruption(std::function<bool()> f) {
    state_->interrupted = std::move(f);
    if (state_->pool) {
        state_->pool->setInterruption(state_->interrupted);
    }
}
#else
struct Cluster::State {};

Cluster::Cluster(int&, char**&) : state_(std::make_unique<State>()) {
    gCurrent = this;
}

Cluster::~Cluster() {
    gCurrent = nullptr;
}

bool Cluster::isWorker() const {
    return false;
}

int Cluster::serve() {
    return 0;
}

core::SimulationPool* Cluster::pool(int) {
    return nullptr;
}

void Cluster::setInterruption(std::function<bool()>) {
}
#endif

Cluster* Cluster::current() {
    return gCurrent;
}

} // namespace dtf::app

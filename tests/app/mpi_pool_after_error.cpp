// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Run under mpirun by tst_cli (mpiPoolRefusesWorkAfterAnError): rank 0 makes a worker rank fail on a
// batch, then tries another batch, which the pool must refuse rather than run. Prints what happened;
// exits 0 only when both went as they should.
#include "core/control/FsmString.h"
#include "core/mission/MissionFile.h"
#include "core/mpi/MpiSimulationPool.h"

#include <iostream>
#include <stdexcept>

int main(int argc, char** argv) {
    using namespace dtf::core;
    MpiSession session(argc, argv);
    if (!session.active() || session.size() < 2) {
        std::cerr << "run me under mpirun with two ranks or more\n";
        return 2;
    }
    if (session.rank() != 0) {
        return session.serve();
    }
    if (argc < 2) {
        std::cerr << "usage: mpi_pool_after_error MISSION\n";
        return 2;
    }
    MpiSimulationPool pool(session, 1);
    const int mission = pool.addMission(MissionFile::load(argv[1]));
    ControllerDescription stop;
    stop.first = parseFsmString("--nstates 1 --s0 1");
    try {
        pool.run({{mission + 7, stop, 1}}); // a mission the workers do not know
        std::cout << "first batch: no error\n";
        return 1;
    } catch (const std::runtime_error& e) {
        std::cout << "first batch: " << e.what() << "\n";
    }
    try {
        pool.run({{mission, stop, 1}});
        std::cout << "second batch: ran\n";
        return 1;
    } catch (const std::runtime_error& e) {
        std::cout << "second batch: " << e.what() << "\n";
    }
    return 0;
}

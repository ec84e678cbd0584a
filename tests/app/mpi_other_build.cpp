// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Run under mpirun by tst_cli (mpiRankOfAnotherBuildIsRefused): one rank speaks the MPI wire of another
// build (a newer version of MpiMessage's format), the other is this build's, and what this build's says is
// printed. Exits 0 when the exchange went as it should.
//
//   mpi_other_build foreign-worker   rank 0 makes the pool; the other ranks answer its hello as another build
//   mpi_other_build foreign-rank0    rank 0 greets as another build; the other ranks serve()
#include "core/mpi/MpiMessage.h"
#include "core/mpi/MpiSimulationPool.h"

#include <mpi.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <string>

namespace {
using dtf::core::MpiMessage;

/// A message of this build's as the next version of the wire would write it.
std::string fromAnotherBuild(const std::string& message) {
    nlohmann::json j = nlohmann::json::parse(message);
    j["version"] = MpiMessage::kVersion + 1;
    j["dtf"] = "9.9.9";
    return j.dump();
}

std::string receiveText(int source, int tag) {
    MPI_Status status{};
    MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string text(static_cast<std::size_t>(count), '\0');
    MPI_Recv(text.data(), count, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return text;
}

void send(const std::string& text, int to, int tag) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}
} // namespace

int main(int argc, char** argv) {
    dtf::core::MpiSession session(argc, argv);
    const std::string mode = argc > 1 ? argv[1] : "";
    if (!session.active() || session.size() < 2 || (mode != "foreign-worker" && mode != "foreign-rank0")) {
        std::cerr << "usage: mpirun -np 2 mpi_other_build foreign-worker|foreign-rank0\n";
        return 2;
    }
    if (mode == "foreign-worker") {
        if (session.rank() != 0) {
            (void)receiveText(0, MpiMessage::kGreeting);
            send(fromAnotherBuild(MpiMessage::ready(1)), 0, MpiMessage::kGreeting);
            MPI_Recv(nullptr, 0, MPI_CHAR, 0, MpiMessage::kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return 0;
        }
        try {
            dtf::core::MpiSimulationPool pool(session, 1);
            std::cout << "the pool took a rank of another build\n";
            return 1;
        } catch (const dtf::core::MpiMessageError& e) {
            std::cout << "refused: " << e.what() << "\n";
            return 0;
        }
    }
    if (session.rank() != 0) {
        const int status = session.serve();
        std::cout << "rank " << session.rank() << " stopped with status " << status << "\n";
        return 0;
    }
    for (int w = 1; w < session.size(); ++w) {
        send(fromAnotherBuild(MpiMessage::hello(1)), w, MpiMessage::kGreeting);
    }
    for (int w = 1; w < session.size(); ++w) {
        std::cout << "rank " << w << " answered: " << receiveText(w, MpiMessage::kError) << "\n";
    }
    for (int w = 1; w < session.size(); ++w) {
        MPI_Send(nullptr, 0, MPI_CHAR, w, MpiMessage::kStop, MPI_COMM_WORLD);
    }
    return 0;
}

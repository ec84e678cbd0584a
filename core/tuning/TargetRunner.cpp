// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/TargetRunner.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace dtf::core {

TargetRunner::TargetRunner(std::string runner, std::string execDir, std::vector<std::string> instances,
                           const TuningSpace& space, int digits)
    : runner_(std::move(runner)), execDir_(std::move(execDir)), instances_(std::move(instances)),
      space_(space), digits_(digits) {
}

std::vector<std::string> TargetRunner::arguments(const Configuration& c, int id, int instance,
                                                 std::uint64_t seed) const {
    std::vector<std::string> args{runner_, std::to_string(id), std::to_string(instance + 1) + suffix_,
                                  std::to_string(seed), instances_.at(static_cast<std::size_t>(instance))};
    // irace glues each switch to its value and hands the line to a shell, which splits it at spaces.
    std::istringstream words(space_.commandLine(c, digits_));
    for (std::string w; words >> w;) {
        args.push_back(w);
    }
    return args;
}

double TargetRunner::operator()(const Configuration& c, int id, int instance, std::uint64_t seed) const {
    for (int left = retries_;; --left) {
        try {
            return once(c, id, instance, seed);
        } catch (const TargetRunnerError& e) {
            if (left <= 0) {
                if (retries_ > 0) {
                    throw TargetRunnerError(std::string(e.what()) + " (after " + std::to_string(retries_) +
                                            (retries_ == 1 ? " retry)" : " retries)"));
                }
                throw;
            }
            if (note_) {
                note_("Retrying (" + std::to_string(left) + " left): " + e.what());
            }
        }
    }
}

double TargetRunner::once(const Configuration& c, int id, int instance, std::uint64_t seed) const {
    const std::vector<std::string> args = arguments(c, id, instance, seed);
    std::string call;
    for (const std::string& a : args) {
        call += (call.empty() ? "" : " ") + a;
    }
    int pipefd[2];
    if (pipe2(pipefd, O_CLOEXEC) != 0) {
        throw TargetRunnerError("cannot start the target runner: " + std::string(std::strerror(errno)));
    }
    std::vector<char*> argv;
    for (const std::string& a : args) {
        argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    // posix_spawn, not fork: it does not copy the tuner's address space, which would cost more per
    // experiment than all of the tuner's own work.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipefd[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, pipefd[1], STDERR_FILENO);
    posix_spawn_file_actions_addchdir_np(&actions, execDir_.c_str());
    pid_t child = 0;
    const int spawned = posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        close(pipefd[0]);
        close(pipefd[1]);
        throw TargetRunnerError("target runner could not be executed (" +
                                std::string(std::strerror(spawned)) + "): `" + call + "`");
    }
    close(pipefd[1]);
    std::string output;
    char buffer[4096];
    for (ssize_t n; (n = read(pipefd[0], buffer, sizeof buffer)) != 0;) {
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            break;
        }
        output.append(buffer, static_cast<std::size_t>(n));
    }
    close(pipefd[0]);
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    const auto fail = [&](const std::string& why) {
        std::string shown = output.substr(0, 300);
        for (char& ch : shown) {
            ch = ch == '\n' ? ' ' : ch;
        }
        throw TargetRunnerError("target runner " + why + ": `" + call + "`" +
                                (shown.empty() ? "" : " printed \"" + shown + "\""));
    };
    if (!WIFEXITED(status)) {
        fail("was killed by signal " + std::to_string(WTERMSIG(status)));
    }
    if (WEXITSTATUS(status) != 0) {
        fail("exited with status " + std::to_string(WEXITSTATUS(status)));
    }
    std::istringstream tokens(output);
    std::vector<double> numbers;
    for (std::string t; tokens >> t;) {
        if (t == "Inf" || t == "inf") {
            numbers.push_back(INFINITY);
            continue;
        }
        std::istringstream one(t);
        double v = 0.0;
        if (!(one >> v) || !one.eof()) {
            fail("printed something that is not a number");
        }
        numbers.push_back(v);
    }
    if (numbers.empty() || numbers.size() > 2) {
        fail(numbers.empty() ? "printed no cost" : "printed more than two numbers");
    }
    return numbers[0];
}

} // namespace dtf::core

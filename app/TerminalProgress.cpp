// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/TerminalProgress.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace dtf::app {

namespace {
std::atomic<int> gSignals{0};

extern "C" void onSignal(int signal) {
    if (gSignals.fetch_add(1) > 0) { // the second one: leave at once
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
}

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

TerminalProgress::TerminalProgress(std::string prefix, double interval)
    : prefix_(std::move(prefix)), interval_(interval), terminal_(isatty(STDERR_FILENO) == 1) {
}

TerminalProgress::~TerminalProgress() {
    done();
}

void TerminalProgress::show(const core::DesignProgress& p) {
    const double t = now();
    const int iteration = p.loop * 1000 + p.iteration;
    if (!terminal_ && t - last_ < interval_ && iteration == lastIteration_) {
        return;
    }
    if (terminal_ && t - last_ < 0.2 && iteration == lastIteration_) {
        return; // a terminal line at most five times a second
    }
    last_ = t;
    lastIteration_ = iteration;
    std::string loop;
    if (p.loops > 1) {
        loop = "sub-mission " + std::to_string(p.loop) + "/" + std::to_string(p.loops) + ", ";
    }
    std::fprintf(
        stderr, "%s%s%siteration %d/%d, race %d step %d, %lld/%lld experiments, %s elapsed, %s left%s",
        terminal_ ? "\r" : "", prefix_.c_str(), loop.c_str(), p.iteration, p.iterations, p.race.iteration,
        p.race.raceStep, p.used, p.budget, base::formatDuration(p.elapsedSeconds).c_str(),
        p.estimatedSecondsLeft > 0 ? ("about " + base::formatDuration(p.estimatedSecondsLeft)).c_str() : "?",
        terminal_ ? "\033[K" : "\n");
    std::fflush(stderr);
    shown_ = true;
}

void TerminalProgress::done() {
    if (terminal_ && shown_) {
        std::fputc('\n', stderr);
    }
    shown_ = false;
}

StopOnSignal::StopOnSignal(Cluster* cluster) : cluster_(cluster) {
    gSignals = 0;
    if (cluster_ != nullptr) {
        cluster_->setInterruption([this] { return stopped(); });
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    // request_stop is not async-signal-safe: the handler only counts, this thread passes it on.
    watcher_ = std::jthread([this](std::stop_token own) {
        while (!own.stop_requested()) {
            if (gSignals.load() > 0) {
                source_.request_stop();
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    });
}

StopOnSignal::~StopOnSignal() {
    if (cluster_ != nullptr) {
        cluster_->setInterruption({});
    }
    watcher_.request_stop();
    watcher_.join();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

} // namespace dtf::app

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/BackgroundJob.h"

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace dtf::ui {

void BackgroundJob::start() {
    if (running_) {
        return;
    }
    running_ = true;
    thread_ = std::jthread([this](std::stop_token stop) {
#ifdef __linux__
        // Linux keeps a nice value per thread, and the simulation threads this one starts inherit it.
        ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
#endif
        work(std::move(stop));
    });
}

void BackgroundJob::cancel() {
    thread_.request_stop();
}

void BackgroundJob::stopAndWait() {
    cancel();
    if (thread_.joinable()) {
        thread_.join();
    }
}

} // namespace dtf::ui

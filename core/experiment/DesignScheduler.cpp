// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/experiment/DesignScheduler.h"

#include "core/evaluation/RankedPool.h"

#include <condition_variable>
#include <exception>
#include <list>
#include <mutex>
#include <thread>

namespace dtf::core {

DesignScheduler::DesignScheduler(SimulationPool& pool, int maxOpen)
    : pool_(pool), maxOpen_(maxOpen > 0 ? maxOpen : defaultOpen(pool)) {
}

int DesignScheduler::defaultOpen(const SimulationPool& pool) {
    return pool.slotCount() + 1;
}

bool DesignScheduler::run(const std::vector<Task>& tasks, std::stop_token stop,
                          const std::function<void(std::size_t)>& finished) {
    std::stop_source designs; // stops every open design: on `stop`, or when one of them fails
    const std::stop_callback forward(stop, [&designs] { designs.request_stop(); });
    std::mutex mutex;
    std::condition_variable returned;
    std::exception_ptr failure;
    bool complete = true;
    int open = 0;
    struct Open {
        std::thread thread;
        bool done = false;
    };
    std::list<Open> threads;
    std::unique_lock lock(mutex);
    for (std::size_t next = 0; next < tasks.size() || open > 0;) {
        // Joined as they end, so that a long experiment keeps no more threads than designs open.
        for (auto it = threads.begin(); it != threads.end();) {
            if (it->done) {
                it->thread.join();
                it = threads.erase(it);
            } else {
                ++it;
            }
        }
        if (next < tasks.size() && open < maxOpen_ && !designs.stop_requested()) {
            const std::size_t index = next++;
            ++open;
            Open& slot = threads.emplace_back();
            slot.thread = std::thread([&, index, &done = slot.done] {
                RankedPool view(pool_, static_cast<int>(index));
                bool ok = false;
                std::exception_ptr error;
                try {
                    ok = tasks[index](view, designs.get_token());
                } catch (...) {
                    error = std::current_exception();
                }
                const std::lock_guard guard(mutex);
                if (error) {
                    if (!failure) {
                        failure = error;
                    }
                    designs.request_stop();
                } else if (!ok) {
                    complete = false;
                } else if (finished) {
                    try {
                        finished(index);
                    } catch (...) {
                        if (!failure) {
                            failure = std::current_exception();
                        }
                        designs.request_stop();
                    }
                }
                done = true;
                --open;
                returned.notify_all();
            });
            continue;
        }
        if (next < tasks.size() && designs.stop_requested() && open == 0) {
            complete = false; // stopped before these began
            break;
        }
        returned.wait(lock);
    }
    lock.unlock();
    for (Open& t : threads) {
        t.thread.join();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    return complete && !designs.stop_requested();
}

} // namespace dtf::core

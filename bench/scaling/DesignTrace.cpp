// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/scaling/DesignTrace.h"

#include "base/AtomicFile.h"
#include "base/JsonFile.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace dtf::bench {

long long DesignTrace::jobCount() const {
    long long n = 0;
    for (const Batch& b : batches) {
        n += static_cast<long long>(b.jobs.size());
    }
    return n;
}

double DesignTrace::jobSeconds() const {
    double s = 0.0;
    for (const Batch& b : batches) {
        for (const float j : b.jobs) {
            s += j;
        }
    }
    return s;
}

double DesignTrace::gapSeconds() const {
    double s = tail;
    for (const Batch& b : batches) {
        s += b.gap;
    }
    return s;
}

void DesignTrace::save(const std::string& path) const {
    nlohmann::json list = nlohmann::json::array();
    for (const Batch& b : batches) {
        list.push_back({{"gap", b.gap}, {"jobs", b.jobs}});
    }
    const nlohmann::json j = {
        {"format", "dtf-design-trace"}, {"version", 1}, {"name", name}, {"tail", tail}, {"batches", list}};
    base::AtomicFile::writeAll(path, j.dump() + "\n");
}

DesignTrace DesignTrace::load(const std::string& path) {
    try {
        const nlohmann::json j = base::loadJson(path);
        const base::JsonField root(j, path);
        base::checkFormatVersion(root, "dtf-design-trace", 1);
        DesignTrace t;
        t.name = root["name"].string();
        t.tail = root["tail"].number();
        const base::JsonField batches = root["batches"];
        for (std::size_t n = 0; n < batches.size(); ++n) {
            Batch b;
            b.gap = batches[n]["gap"].number();
            b.jobs = batches[n]["jobs"].raw().get<std::vector<float>>();
            t.batches.push_back(std::move(b));
        }
        return t;
    } catch (const base::JsonFileError& e) {
        throw std::runtime_error(e.what());
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path + ": " + base::jsonErrorText(e));
    }
}

} // namespace dtf::bench

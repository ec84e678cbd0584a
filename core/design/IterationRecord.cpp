// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/IterationRecord.h"

#include "core/control/FsmString.h"

namespace dtf::core {

namespace {
std::vector<double> numbers(const base::JsonField& f) {
    std::vector<double> out;
    for (std::size_t i = 0; i < f.size(); ++i) {
        out.push_back(f[i].number());
    }
    return out;
}
} // namespace

IterationRecord IterationRecord::fromJson(const base::JsonField& j) {
    IterationRecord r;
    r.loop = j["loop"].integerIn(1, 1000);
    r.iteration = j["iteration"].integerIn(0, 1'000'000);
    const base::JsonField w = j["weights"];
    for (std::size_t k = 0; k < w.size(); ++k) {
        r.weights.push_back(numbers(w[k]));
    }
    r.margins = numbers(j["margins"]);
    r.distances = numbers(j["distances"]);
    r.l2 = j["l2"].number();
    if (const auto mu = j.optional("mu")) {
        for (std::size_t k = 0; k < mu->size(); ++k) {
            r.mu.push_back(numbers((*mu)[k]));
        }
    }
    if (const auto c = j.optional("controller")) {
        try {
            r.machine = parseFsmString(c->string());
        } catch (const FsmStringError& e) {
            c->fail(e.what());
        }
    }
    return r;
}

nlohmann::json IterationRecord::json() const {
    return {{"loop", loop},       {"iteration", iteration}, {"weights", weights},
            {"margins", margins}, {"distances", distances}, {"l2", l2}};
}

} // namespace dtf::core

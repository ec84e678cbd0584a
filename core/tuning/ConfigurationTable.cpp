// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/ConfigurationTable.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dtf::core {

std::vector<int> iraceParameterOrder(const TuningSpace& space) {
    const auto& ps = space.parameters();
    std::vector<int> depth(ps.size(), 0);
    for (int i : space.order()) { // every parameter comes after those it depends on
        const TuningParameter& p = ps[static_cast<std::size_t>(i)];
        std::vector<std::string> names = p.lower.names();
        names.insert(names.end(), p.upper.names().begin(), p.upper.names().end());
        if (p.condition) {
            names.insert(names.end(), p.condition->names().begin(), p.condition->names().end());
        }
        for (const std::string& n : names) {
            auto& d = depth[static_cast<std::size_t>(i)];
            d = std::max(d, depth[static_cast<std::size_t>(space.indexOf(n))] + 1);
        }
    }
    std::vector<int> order(ps.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return depth[static_cast<std::size_t>(a)] < depth[static_cast<std::size_t>(b)];
    });
    return order;
}

RTable configurationTable(const TuningSpace& space, const std::vector<Configuration>& configurations,
                          const std::vector<int>& ids, int digits) {
    const auto& ps = space.parameters();
    RTable table;
    for (int id : ids) {
        table.rowNames.push_back(std::to_string(id));
    }
    const auto value = [&](int id, std::size_t i) -> const Value& {
        return configurations[static_cast<std::size_t>(id - 1)][i];
    };
    for (int k : iraceParameterOrder(space)) {
        const auto i = static_cast<std::size_t>(k);
        table.columnNames.push_back(ps[i].name);
        std::vector<std::string> column;
        if (ps[i].isNumeric()) {
            std::vector<double> xs;
            for (int id : ids) {
                xs.push_back(value(id, i).isNa() ? std::nan("") : value(id, i).number);
            }
            column = rColumn(xs);
        } else {
            for (int id : ids) {
                column.push_back(value(id, i).isNa() ? "<NA>"
                                                     : TuningSpace::format(value(id, i), ps[i].type, digits));
            }
        }
        table.columns.push_back(std::move(column));
    }
    return table;
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/RTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>

namespace dtf::core {

std::vector<std::string> rColumn(const std::vector<double>& xs) {
    int decimals = 0;
    for (double x : xs) {
        if (!std::isfinite(x) || x == 0.0) {
            continue;
        }
        // The fewest significant digits (up to R's 7) that give the same number as 7 do.
        char full[64], shorter[64];
        std::snprintf(full, sizeof full, "%.6e", x);
        const double seven = std::strtod(full, nullptr);
        int sig = 7;
        for (int k = 1; k < 7; ++k) {
            std::snprintf(shorter, sizeof shorter, "%.*e", k - 1, x);
            if (std::strtod(shorter, nullptr) == seven) {
                sig = k;
                break;
            }
        }
        const int exponent = static_cast<int>(std::floor(std::log10(std::abs(seven))));
        decimals = std::max(decimals, sig - 1 - exponent);
    }
    std::vector<std::string> out;
    for (double x : xs) {
        if (std::isnan(x)) {
            out.emplace_back("NA");
        } else if (std::isinf(x)) {
            out.emplace_back(x > 0 ? "Inf" : "-Inf");
        } else {
            char b[64];
            std::snprintf(b, sizeof b, "%.*f", decimals, x);
            out.emplace_back(b);
        }
    }
    return out;
}

void RTable::print(std::ostream& out) const {
    std::size_t rowWidth = 0;
    for (const std::string& r : rowNames) {
        rowWidth = std::max(rowWidth, r.size());
    }
    std::vector<std::size_t> widths;
    for (std::size_t k = 0; k < columnNames.size(); ++k) {
        std::size_t w = columnNames[k].size();
        for (const std::string& v : columns[k]) {
            w = std::max(w, v.size());
        }
        widths.push_back(w);
    }
    out << std::string(rowWidth, ' ');
    for (std::size_t k = 0; k < columnNames.size(); ++k) {
        out << " " << std::setw(static_cast<int>(widths[k])) << columnNames[k];
    }
    out << "\n";
    for (std::size_t r = 0; r < rowNames.size(); ++r) {
        out << std::left << std::setw(static_cast<int>(rowWidth)) << rowNames[r] << std::right;
        for (std::size_t k = 0; k < columnNames.size(); ++k) {
            out << " " << std::setw(static_cast<int>(widths[k])) << columns[k][r];
        }
        out << "\n";
    }
}

} // namespace dtf::core

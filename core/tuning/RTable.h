// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace dtf::core {

/// Numbers as R prints a column of them: 7 significant digits, trailing zeros dropped, and one number of
/// decimals for the whole column (the most any of its numbers needs); NaN as NA, infinities as Inf and -Inf.
/// Never in scientific notation.
std::vector<std::string> rColumn(const std::vector<double>& xs);

/// A table as R prints a data frame or a matrix: row names left-aligned, each column right-aligned under its
/// name, one space between columns.
struct RTable {
    std::vector<std::string> rowNames;
    std::vector<std::string> columnNames;
    std::vector<std::vector<std::string>> columns; ///< one per name, one cell per row

    /// The line of names, then a line per row.
    void print(std::ostream& out) const;
};

} // namespace dtf::core

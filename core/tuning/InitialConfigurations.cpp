// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/InitialConfigurations.h"

#include "base/ReadFile.h"
#include "core/tuning/TextLines.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace dtf::core {

namespace {
using Type = TuningParameter::Type;

/// The blank-separated fields of a row, as R's read.table splits them ("a b" in quotes is one field).
std::vector<std::string> fields(const std::string& line, const std::string& where) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < line.size()) {
        if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
            ++i;
            continue;
        }
        if (line[i] == '"' || line[i] == '\'') {
            const std::size_t end = line.find(line[i], i + 1);
            if (end == std::string::npos) {
                throw ConfigurationsFileError(where + ": a quote is not closed");
            }
            out.push_back(line.substr(i + 1, end - i - 1));
            i = end + 1;
            continue;
        }
        const std::size_t end = line.find_first_of(" \t\r", i);
        out.push_back(line.substr(i, end == std::string::npos ? std::string::npos : end - i));
        i = end == std::string::npos ? line.size() : end;
    }
    return out;
}

std::optional<double> numberIn(const std::string& s) {
    std::istringstream is(s);
    double d = 0.0;
    if (!(is >> d) || !is.eof() || !std::isfinite(d)) {
        return std::nullopt;
    }
    return d;
}

/// The value a fixed parameter always has.
Value fixedValue(const TuningParameter& p) {
    return p.isNumeric() ? Value::of(p.lower.evaluateWith({}).number) : Value::of(p.values.front());
}
} // namespace

std::vector<InitialConfiguration>
parseInitialConfigurations(const std::string& text, const std::string& source, const TuningSpace& space) {
    const auto& ps = space.parameters();
    std::istringstream in(text);
    std::string line;
    int number = 0;
    std::vector<int> columnOf(ps.size(), -1); // parameter -> column, -1: not in the file
    std::vector<std::string> header;
    int headerLine = 0;
    std::vector<InitialConfiguration> out;
    while (std::getline(in, line)) {
        ++number;
        const std::string row = trim(withoutComment(line));
        if (row.empty()) {
            continue;
        }
        const std::string where = source + ":" + std::to_string(number);
        const std::vector<std::string> fs = fields(row, where);
        if (header.empty()) {
            headerLine = number;
            for (std::size_t k = 0; k < fs.size(); ++k) {
                const std::string& name = fs[k];
                const int i = space.indexOf(name);
                const std::string column = where + ": column " + std::to_string(k + 1);
                if (i < 0) {
                    throw ConfigurationsFileError(column + ": \"" + name + "\" is not a parameter");
                }
                if (columnOf[static_cast<std::size_t>(i)] >= 0) {
                    throw ConfigurationsFileError(column + ": parameter " + name + " has a column already");
                }
                columnOf[static_cast<std::size_t>(i)] = static_cast<int>(k);
                header.push_back(name);
            }
            for (std::size_t i = 0; i < ps.size(); ++i) {
                if (columnOf[i] < 0 && !ps[i].isFixed()) {
                    throw ConfigurationsFileError(where + ": no column for parameter " + ps[i].name +
                                                  " (the first row names the parameters)");
                }
            }
            continue;
        }
        if (fs.size() != header.size()) {
            throw ConfigurationsFileError(where + ": " + std::to_string(fs.size()) + " values for the " +
                                          std::to_string(header.size()) + " columns of line " +
                                          std::to_string(headerLine));
        }
        Configuration c(ps.size(), Value::na());
        // In the space's order, so that conditions and bounds see the values they depend on.
        for (const int i : space.order()) {
            const TuningParameter& p = ps[static_cast<std::size_t>(i)];
            const int k = columnOf[static_cast<std::size_t>(i)];
            const bool active = space.isActive(i, c);
            if (k < 0) { // a fixed parameter left out
                c[static_cast<std::size_t>(i)] = active ? fixedValue(p) : Value::na();
                continue;
            }
            const std::string& f = fs[static_cast<std::size_t>(k)];
            const std::string column = where + ": column " + std::to_string(k + 1) + " (" + p.name + ")";
            const bool na = f == "NA"; // read.table reads a quoted "NA" as NA too
            if (!active) {
                if (!na) {
                    throw ConfigurationsFileError(
                        column + ": \"" + f + "\" for a parameter whose condition (" +
                        (p.condition ? p.condition->text() : "") + ") is false in this row: it must be NA");
                }
                continue;
            }
            if (na) {
                throw ConfigurationsFileError(column + ": NA for a parameter that is active in this row" +
                                              (p.condition ? " (" + p.condition->text() + " is true)" : ""));
            }
            if (!p.isNumeric()) {
                if (std::find(p.values.begin(), p.values.end(), f) == p.values.end()) {
                    std::string domain;
                    for (const std::string& v : p.values) {
                        domain += (domain.empty() ? "" : ", ") + v;
                    }
                    throw ConfigurationsFileError(column + ": \"" + f + "\" is not one of " + domain);
                }
                c[static_cast<std::size_t>(i)] = Value::of(f);
                continue;
            }
            const std::optional<double> v = numberIn(f);
            if (!v) {
                throw ConfigurationsFileError(column + ": \"" + f + "\" is not a number");
            }
            if (p.type == Type::Integer && *v != std::floor(*v)) {
                throw ConfigurationsFileError(column + ": " + f + " is not an integer");
            }
            const double value = *v;
            const double lo = space.lowerBound(i, c), hi = space.upperBound(i, c);
            if (!(value >= lo && value <= hi)) {
                std::ostringstream range;
                range << "[" << lo << ", " << hi << "]";
                throw ConfigurationsFileError(column + ": " + f + " is outside its domain " + range.str());
            }
            c[static_cast<std::size_t>(i)] = Value::of(value);
        }
        for (const InitialConfiguration& earlier : out) { // irace refuses duplicates too
            if (earlier.configuration == c) {
                throw ConfigurationsFileError(where + ": the same configuration as line " +
                                              std::to_string(earlier.line));
            }
        }
        out.push_back({std::move(c), number});
    }
    if (header.empty()) {
        throw ConfigurationsFileError(source + ": no header (the first row names the parameters)");
    }
    return out;
}

std::vector<InitialConfiguration> loadInitialConfigurations(const std::string& path,
                                                            const TuningSpace& space) {
    const std::optional<std::string> text = base::readFile(path);
    if (!text) {
        throw ConfigurationsFileError(path + ": cannot be read");
    }
    return parseInitialConfigurations(*text, path, space);
}

AllowedConfigurations dropForbidden(std::vector<InitialConfiguration> initial, const std::string& source,
                                    const ForbiddenConfigurations& forbidden) {
    AllowedConfigurations allowed;
    for (InitialConfiguration& c : initial) {
        if (const auto* rule = forbidden.forbidding(c.configuration)) {
            allowed.warnings.push_back(source + ":" + std::to_string(c.line) +
                                       ": the initial configuration is forbidden by " + forbidden.source() +
                                       ":" + std::to_string(rule->line) + " (" + rule->expression.text() +
                                       "); dropped");
        } else {
            allowed.configurations.push_back(std::move(c.configuration));
        }
    }
    return allowed;
}

} // namespace dtf::core

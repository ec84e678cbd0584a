// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/Expression.h"
#include "core/tuning/TuningSpace.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

/// A forbidden file that cannot be used; what() names the file, the line and the problem.
class ForbiddenFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// irace's forbidden configurations (its `forbiddenFile`): one R expression over the parameters per line,
/// `#` comments. A configuration for which any expression is TRUE is forbidden: the race never samples or
/// evaluates it. An expression that comes out NA (it reads an inactive parameter) does not forbid, as in
/// irace.
class ForbiddenConfigurations {
public:
    struct Rule {
        Expression expression;
        int line = 0;
    };

    ForbiddenConfigurations() = default;
    /// `source` names the file in messages ("forbidden.txt:3: ...").
    static ForbiddenConfigurations parse(const std::string& text, const std::string& source,
                                         const TuningSpace& space);
    static ForbiddenConfigurations load(const std::string& path, const TuningSpace& space);

    /// The first rule that forbids `c`, or nullptr.
    const Rule* forbidding(const Configuration& c) const;
    bool forbids(const Configuration& c) const { return forbidding(c) != nullptr; }

    const std::vector<Rule>& rules() const { return rules_; }
    const std::string& source() const { return source_; }
    bool empty() const { return rules_.empty(); }

private:
    std::vector<Rule> rules_;
    std::vector<std::vector<int>> indices_; ///< per rule, the parameter index of each name it reads
    std::string source_;
};

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/ForbiddenConfigurations.h"

#include "base/ReadFile.h"
#include "core/tuning/TextLines.h"

#include <sstream>

namespace dtf::core {

ForbiddenConfigurations ForbiddenConfigurations::parse(const std::string& text, const std::string& source,
                                                       const TuningSpace& space) {
    ForbiddenConfigurations f;
    f.source_ = source;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const std::string expression = trim(withoutComment(line));
        if (expression.empty()) {
            continue;
        }
        const std::string where = source + ":" + std::to_string(number) + ": ";
        Rule rule;
        try {
            rule.expression = Expression::parse(expression);
        } catch (const ExpressionError& e) {
            throw ForbiddenFileError(where + "\"" + expression + "\": " + e.what());
        }
        rule.line = number;
        std::vector<int> indices;
        for (const std::string& name : rule.expression.names()) {
            const int i = space.indexOf(name);
            if (i < 0) {
                throw ForbiddenFileError(where + "\"" + name + "\" in \"" + expression +
                                         "\" is not a parameter");
            }
            indices.push_back(i);
        }
        f.rules_.push_back(std::move(rule));
        f.indices_.push_back(std::move(indices));
    }
    return f;
}

ForbiddenConfigurations ForbiddenConfigurations::load(const std::string& path, const TuningSpace& space) {
    const std::optional<std::string> text = base::readFile(path);
    if (!text) {
        throw ForbiddenFileError(path + ": cannot be read");
    }
    return parse(*text, path, space);
}

const ForbiddenConfigurations::Rule* ForbiddenConfigurations::forbidding(const Configuration& c) const {
    std::vector<Value> values;
    for (std::size_t r = 0; r < rules_.size(); ++r) {
        values.clear();
        for (int i : indices_[r]) {
            values.push_back(c[static_cast<std::size_t>(i)]);
        }
        if (isTrue(rules_[r].expression.evaluateWith(values))) {
            return &rules_[r];
        }
    }
    return nullptr;
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/ForbiddenConfigurations.h"
#include "core/tuning/TuningSpace.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

/// A configurations file that cannot be used; what() names the file, the line, the column and the problem.
class ConfigurationsFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// irace's initial configurations (its `configurationsFile`): a table whose first row names the
/// parameters, one configuration per further row, values separated by blanks, texts optionally quoted, NA
/// for an inactive parameter, `#` comments. Every parameter that is not fixed needs a column (a fixed one
/// may be left out and takes its one value); each row is checked against the space: every value in its
/// domain (with the bounds the row's own values give), active parameters with a value and inactive ones NA,
/// no row twice. Numbers are kept as written, as irace keeps them.
struct InitialConfiguration {
    Configuration configuration;
    int line = 0; ///< where it was read
};

std::vector<InitialConfiguration>
parseInitialConfigurations(const std::string& text, const std::string& source, const TuningSpace& space);
std::vector<InitialConfiguration> loadInitialConfigurations(const std::string& path,
                                                            const TuningSpace& space);

/// Initial configurations without the forbidden ones, which irace drops with a warning.
struct AllowedConfigurations {
    std::vector<Configuration> configurations; ///< the others, in file order (ids 1, 2, ... without gaps)
    /// One per row dropped, naming it and the rule: "configurations.txt:4: the initial configuration is
    /// forbidden by forbidden.txt:2 (x < -3); dropped".
    std::vector<std::string> warnings;
};

/// Drops from `initial`, read from `source`, the configurations that `forbidden` forbids.
AllowedConfigurations dropForbidden(std::vector<InitialConfiguration> initial, const std::string& source,
                                    const ForbiddenConfigurations& forbidden);

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>
#include <string_view>

namespace dtf::core {

/// What dtf does with an option of irace's scenario.
enum class OptionStatus {
    Honoured, ///< read and used as irace uses it
    InPart,   ///< honoured for some values, refused for the others (testType: the t-tests are refused)
    NoEffect, ///< irace uses it only with an option dtf refuses: accepted with any value, and unused
    Refused,  ///< refused unless at irace's default (dtf tune --ignore-unsupported runs without it)
};

/// One option of irace 3.5's scenario and what dtf does with it.
struct ScenarioOption {
    std::string_view name;
    std::string_view iraceDefault; ///< as irace 3.5's defaultScenario() gives it ("" for none)
    OptionStatus status;
    /// Honoured: what it sets. NoEffect: the refused option it needs. InPart and Refused: why dtf does not do
    /// it and what to do instead, as the refusal says it.
    std::string_view reason;
};

/// Every option of irace 3.5 (names(defaultScenario()) of Debian's r-cran-irace 3.5), in irace's order: the
/// one table that the scenario reader follows and that docs/iterated-frace.md ("Scenario options") lists,
/// row for row.
std::span<const ScenarioOption> scenarioOptions();

/// The option called `name`, or nullptr when irace 3.5 has none.
const ScenarioOption* findScenarioOption(std::string_view name);

/// The option a misspelt `name` most likely meant (at most two edits away, letter case aside), or "".
std::string_view closestScenarioOption(std::string_view name);

} // namespace dtf::core

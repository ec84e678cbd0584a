// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/RTable.h"
#include "core/tuning/TuningSpace.h"

#include <vector>

namespace dtf::core {

/// The parameters of `space` in the order irace prints them: a stable sort by depth, those without
/// conditions or dependent bounds first, each other one after what it depends on. Indices into
/// space.parameters().
std::vector<int> iraceParameterOrder(const TuningSpace& space);

/// Configurations as irace prints a table of them: a row per id (from 1, into `configurations`), a column per
/// parameter in iraceParameterOrder(); integers and reals as an R column (NA when inactive), the other
/// values as TuningSpace::format writes them (<NA> when inactive).
RTable configurationTable(const TuningSpace& space, const std::vector<Configuration>& configurations,
                          const std::vector<int>& ids, int digits);

} // namespace dtf::core

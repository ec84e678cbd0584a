// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace dtf::sim {

/// The simulator's model: what the robots, their sensors, the modules and the physics do, and so what a
/// seed's run looks like. It goes up by one whenever a change moves simulated behaviour, never for a
/// change of speed alone (those keep every run bit-identical). Run folders record it, so that results of
/// two models are never pooled or resumed into one another unnoticed; sim/README.md lists every model and
/// the commit that builds it.
inline constexpr int kSimulatorModel = 1;

} // namespace dtf::sim

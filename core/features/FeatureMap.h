// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/FloorPatch.h"

#include <span>
#include <string>
#include <vector>

namespace dtf::core {

/// The feature map phi of a swarm's positions (docs/model.md, "Features and scores"): for
/// each floor patch in order, the values 10^(-2 D / d) of each robot's distance D to the patch (0 inside),
/// sorted in decreasing order; then the same of each robot's distance to its nearest peer. d = sqrt(3) m,
/// the arena's flat-to-flat width. With the paper's 3 patches and 20 robots: 80 values in [0, 1].
///
/// This is the one definition of the features: learning, evaluation and the views all call it.
class FeatureMap {
public:
    static constexpr double kArenaWidth = 1.7320508075688772; ///< d = sqrt(3) m

    /// 10^(-2 D / d): 1 at D = 0, 1/100 at D = d.
    static double transform(double distance);

    /// phi of the given robot positions, (patches + 1) x robots values.
    static std::vector<double> of(std::span<const sim::Vec2> robots,
                                  std::span<const sim::FloorPatch> patches);

    /// A name per value, for tables: "white disc 1" .. "white disc 20", ..., "nearest peer 20".
    static std::vector<std::string> labels(std::span<const sim::FloorPatch> patches, int robots);
};

/// Euclidean distance between two feature vectors of the same length.
double featureDistance(std::span<const double> a, std::span<const double> b);

} // namespace dtf::core

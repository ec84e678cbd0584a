// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>
#include <vector>

namespace dtf::core {

/// The max-margin step of apprenticeship learning (docs/model.md, "Apprenticeship learning"):
/// a linear SVM, class-balanced, C = 1 (scikit-learn's SVC defaults, as the public code uses), separating
/// the demonstrations' mean feature vector mu* (label +1) from the mean feature vectors of all earlier
/// policies (label -1). The reward weights are the SVM's normal vector, pointing towards mu*, of unit
/// length; the margin is the smallest w . (mu* - mu_i) over the earlier policies.
struct MaxMarginResult {
    std::vector<double> weights; ///< w, |w| = 1
    double margin = 0.0;         ///< t
    int supportVectors = 0;
};

/// Solved by libsvm. Throws std::invalid_argument when there are no earlier policies or the vectors
/// differ in length.
MaxMarginResult maxMarginStep(std::span<const double> expert,
                              const std::vector<std::vector<double>>& policies);

} // namespace dtf::core

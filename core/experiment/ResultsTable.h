// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignMethod.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

/// A results file that cannot be used; what() names the file, the field and the problem.
class ResultsError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One apprenticeship iteration of a design, as results.json lists it.
struct IterationRecord {
    int loop = 1;
    int iteration = 0;
    std::vector<std::vector<double>> weights; ///< one w per sub-mission of the loop; empty for iteration 0
    std::vector<double> margins;              ///< t per sub-mission of the loop
    std::vector<double> distances;            ///< d per sub-mission of the loop
    double l2 = 0.0;

    /// From a line of a run's iterations.jsonl, or an entry of results.json's "iterations" (the same keys);
    /// throws nlohmann::json::exception naming the missing or mistyped field.
    static IterationRecord fromJson(const nlohmann::json& j);
};

/// One finished design: its fresh-seed score and its iterations.
struct DesignRecord {
    std::string mission;
    DesignMethod method = DesignMethod::Mo;
    int design = 0;
    std::string folder; ///< relative to the experiment folder
    std::vector<std::string> subMissions;
    std::vector<double> distances; ///< d per sub-mission on fresh seeds
    double l2 = 0.0;
    std::vector<IterationRecord> iterations;
    std::vector<std::pair<int, int>> best; ///< (loop, iteration) of the controller kept, per loop

    /// The learned rewards of the controller kept, one w per sub-mission of the mission: the weights its
    /// race used, or, when a loop kept its initial random controller (no weights), that loop's last
    /// weights. Empty for the manual baseline.
    std::vector<std::vector<double>> keptWeights() const;
};

/// Tukey box-plot statistics as ggplot2 draws them: quartiles by linear interpolation (R's type 7), whiskers
/// to the farthest value within 1.5 IQR of the box, the values beyond as outliers, and the notch at
/// median +- 1.58 IQR / sqrt(n) (McGill, Tukey and Larsen: non-overlapping notches are strong evidence that
/// two medians differ).
struct BoxStatistics {
    int n = 0;
    double lowerWhisker = 0.0, q1 = 0.0, median = 0.0, q3 = 0.0, upperWhisker = 0.0;
    double notchLow = 0.0, notchHigh = 0.0;
    std::vector<double> outliers;
    static BoxStatistics of(std::vector<double> values);
};

/// An experiment's results.json (ExperimentProtocol::collect), read into records for tables and figures.
class ResultsTable {
public:
    /// `source` names the file in messages.
    static ResultsTable fromJson(const nlohmann::json& j, const std::string& source);
    /// An experiment folder (its results.json), the file itself, or a folder of finished run folders (the
    /// desktop program's runs).
    static ResultsTable load(const std::string& path);

    const std::vector<DesignRecord>& designs() const { return designs_; }
    /// Missions in the order of the paper's list (others after, by name); methods in DesignMethod order.
    std::vector<std::string> missions() const;
    std::vector<DesignMethod> methods() const;
    std::vector<const DesignRecord*> designs(const std::string& mission, DesignMethod method) const;
    std::vector<double> l2(const std::string& mission, DesignMethod method) const;
    /// The experiment folder (empty when read from JSON alone).
    const std::string& folder() const { return folder_; }

private:
    std::vector<DesignRecord> designs_;
    std::string folder_;
};

} // namespace dtf::core

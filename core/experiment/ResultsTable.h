// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignBudget.h"
#include "core/design/DesignCost.h"
#include "core/design/DesignMethod.h"
#include "core/design/DesignTiming.h"
#include "core/design/IterationRecord.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

/// A results file that cannot be used; what() names the file, the field and the problem.
class ResultsError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One mission of a table: designs are grouped by what their mission is (its identity, a hash of its
/// content), not by its name, so an edited copy of EA is a group of its own, with a label of its own.
struct MissionGroup {
    std::string label;    ///< "EA", or "EA (edited 1)" for another mission named EA
    std::string name;     ///< the mission's name
    std::string identity; ///< missionIdentity() of the mission as run (empty in tables of old files)
    std::vector<std::string> featureLabels; ///< the 80 features on this mission's floor
};

/// What a column of a table is: designs of one method, warm-started or not, at one budget. Designs of two
/// variants are never pooled, so a box or a median always describes one way of designing.
struct DesignVariant {
    DesignMethod method = DesignMethod::Mo;
    bool warmStart = false;
    DesignBudget budget; ///< the racing part left out for the manual baseline, which races nothing

    bool operator==(const DesignVariant&) const = default;
    bool operator<(const DesignVariant& o) const;
};

/// One finished design: its fresh-seed score, its iterations and what it cost.
struct DesignRecord {
    std::string mission; ///< its group's label (MissionGroup::label)
    DesignMethod method = DesignMethod::Mo;
    int design = 0; ///< its seed: designs of one number share it across methods
    bool warmStart = false;
    DesignBudget budget;
    std::string folder; ///< relative to the table's folder
    std::vector<std::string> subMissions;
    std::vector<double> distances; ///< d per sub-mission on fresh seeds
    double l2 = 0.0;
    std::vector<IterationRecord> iterations;
    std::vector<std::pair<int, int>> best; ///< (loop, iteration) of the machine kept, per loop
    std::optional<DesignCost> cost;
    std::optional<DesignTiming> timing;
    int simulatorModel = 1; ///< the simulator model it was designed on (sim/SimulatorModel.h)

    DesignVariant variant() const;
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

/// The finished designs of an experiment or of any folder of run folders, for tables and figures; its
/// JSON is an experiment's results.json.
///
/// Read from run folders (RunFolder), designs are grouped by their mission's identity, and a design found
/// twice (the same mission, method, budget, warm start and seed: a copied folder, a run made again) counts
/// once, with a warning that names both folders.
class ResultsTable {
public:
    static constexpr int kVersion = 2;

    /// The finished runs under `root`, their folders named relative to `base`. `bundledMissions`, when
    /// given, is the folder of the bundled missions: a group whose mission is the bundled one of its name
    /// takes the plain name as its label.
    static ResultsTable fromRuns(const std::string& root, const std::string& base,
                                 const std::string& bundledMissions = {});
    /// The same over several folders: a design found in two of them counts once.
    static ResultsTable fromRuns(const std::vector<std::string>& roots, const std::string& base,
                                 const std::string& bundledMissions = {});
    /// An experiment folder (its runs/), a folder of run folders (the desktop program's runs), or a
    /// results.json file.
    static ResultsTable load(const std::string& path, const std::string& bundledMissions = {});
    /// Several experiment folders or folders of run folders in one table (their designs' folders named as
    /// the paths given name them), or one path as above.
    static ResultsTable load(const std::vector<std::string>& paths, const std::string& bundledMissions = {});
    /// `source` names the file in messages. Reads this version and the first (no format: missions by
    /// name only).
    static ResultsTable fromJson(const nlohmann::json& j, const std::string& source);
    nlohmann::json json() const;
    /// The same table with the designs of these missions only (by label).
    ResultsTable only(const std::vector<std::string>& missions) const;
    /// One row per design ("final": the fresh-seed score) and per apprenticeship iteration ("iteration":
    /// what the design saw); DTF-2SO's loop 1 fills the sub-mission-1 columns, loop 2 those of 2. The
    /// method column is the variant's key(): "2so-seq+warm" for a warm-started design.
    std::string csv() const;

    const std::vector<DesignRecord>& designs() const { return designs_; }
    const std::vector<MissionGroup>& missionGroups() const { return groups_; }
    /// What reading the runs found wrong but could go on without: a design found twice.
    const std::vector<std::string>& warnings() const { return warnings_; }
    /// The groups' labels, in the order of the paper's list (others after, by label).
    std::vector<std::string> missions() const;
    /// The group of a label (nullptr for none).
    const MissionGroup* group(const std::string& label) const;
    /// The variants of the designs, in the order tables list them: by method (allMethods()), cold before
    /// warm, smaller budgets first.
    std::vector<DesignVariant> variants() const;
    /// "DTF-2SO-seq", "DTF-2SO-seq (warm)", and the budget ("DTF-2SO (4 x 10,000)") when the table holds
    /// racing designs of more than one budget.
    std::string label(const DesignVariant& v) const;
    /// The same for CSV columns: "2so-seq", "2so-seq+warm", "2so+4x10000".
    std::string key(const DesignVariant& v) const;
    /// The designs of a mission and variant, by design number.
    std::vector<const DesignRecord*> designs(const std::string& mission, const DesignVariant& v) const;
    std::vector<double> l2(const std::string& mission, const DesignVariant& v) const;
    /// The folder the designs' folders are relative to (empty when read from JSON alone).
    const std::string& folder() const { return folder_; }

private:
    /// Whether the racing designs are of more than one budget (then labels name it).
    bool severalBudgets() const;

    std::vector<DesignRecord> designs_;
    std::vector<MissionGroup> groups_;
    std::vector<std::string> warnings_;
    std::string folder_;
};

} // namespace dtf::core

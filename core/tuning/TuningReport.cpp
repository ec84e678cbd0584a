// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/TuningReport.h"

#include "core/tuning/ConfigurationTable.h"
#include "core/tuning/IraceNote.h"
#include "core/tuning/RTable.h"

namespace dtf::core {

void TuningReport::print(std::ostream& out) const {
    out << "# " << result.used << " experiments in " << result.iterations << " iterations, " << seconds
        << " s\n";
    out << "# Best configurations (first number is the configuration ID; listed from best to worst according "
           "to the sum of ranks):\n";
    configurationTable(space, result.configurations, result.elites, digits).print(out);
    out << "# Best configurations as commandlines (first number is the configuration ID; same order as "
           "above):\n";
    for (int id : result.elites) {
        out << id << "  "
            << space.commandLine(result.configurations[static_cast<std::size_t>(id - 1)], digits) << "\n";
    }
    out << "\n\n# Testing of elite configurations: " << testNbElites
        << " \n# Testing iteration configurations: " << (testIterationElites ? "TRUE" : "FALSE") << " \n";
    if (testNbElites > 0 && !hasTestInstances) {
        out << iraceNote("No test instances, skip testing") << "\n";
    }
    const std::vector<int>& tested = test.configurations;
    if (tested.empty()) {
        return;
    }
    std::string list;
    for (int id : tested) {
        if (!list.empty()) {
            list += ' ';
        }
        list += std::to_string(id);
    }
    out << iraceNote("Testing configurations (in no particular order): " + list) << "\n";
    configurationTable(space, result.configurations, tested, digits).print(out);
    out << iraceNote("Testing results (column number is configuration ID in no particular order):") << "\n";
    RTable costs;
    costs.rowNames = test.instanceIds;
    for (std::size_t c = 0; c < tested.size(); ++c) {
        costs.columnNames.push_back(std::to_string(tested[c]));
        std::vector<double> xs;
        for (const std::vector<double>& row : test.costs) {
            xs.push_back(row[c]);
        }
        costs.columns.push_back(rColumn(xs));
    }
    costs.print(out);
    out << iraceNote("Finished testing") << "\n";
}

nlohmann::json TuningReport::json() const {
    nlohmann::json j;
    j["experiments"] = result.used;
    j["iterations"] = result.iterations;
    j["seconds"] = seconds;
    j["cpuSecondsSelf"] = cpuSecondsSelf;
    j["log"] = log;
    for (int id : result.elites) {
        const Configuration& c = result.configurations[static_cast<std::size_t>(id - 1)];
        nlohmann::json values;
        for (std::size_t i = 0; i < c.size(); ++i) {
            if (!c[i].isNa()) {
                values[space.parameters()[i].name] =
                    TuningSpace::format(c[i], space.parameters()[i].type, digits);
            }
        }
        j["elites"].push_back(
            {{"id", id}, {"values", values}, {"commandLine", space.commandLine(c, digits)}});
    }
    if (!test.configurations.empty()) {
        nlohmann::json t;
        t["configurations"] = test.configurations;
        t["instances"] = test.instanceIds;
        t["seeds"] = test.seeds;
        t["costs"] = test.costs;
        j["testing"] = t;
    }
    return j;
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/ReportCommand.h"

#include "base/AtomicFile.h"
#include "core/experiment/ExperimentReport.h"
#include "core/experiment/ResultsTable.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace dtf::app {

namespace {
struct ReportOptions {
    std::vector<std::string> folders;
    std::string missionsDir;
    std::vector<std::string> missions;
    std::string csv;
    std::string markdown;
};
} // namespace

std::function<int()> addReportCommand(CLI::App& dtf) {
    auto o = std::make_shared<ReportOptions>();
    CLI::App* cmd = dtf.add_subcommand(
        "report",
        "The tables of the finished designs under one or more folders, in one: median L2 per mission "
        "and method with the paired tests, the recommended method against each other, the cost");
    cmd->add_option("folders", o->folders,
                    "Experiment folders, their archives, or any folders of run folders")
        ->required();
    cmd->add_option("--missions", o->missions, "Only these missions, e.g. EA,BA (by their labels)")
        ->delimiter(',');
    cmd->add_option("--missions-dir", o->missionsDir,
                    "The bundled missions: another mission of a bundled name is labelled \"NAME (edited k)\" "
                    "(default: the bundled missions)");
    cmd->add_option("--csv", o->csv,
                    "Also write the designs' table as CSV to this file (an experiment's results.csv, for "
                    "the folders pooled)");
    cmd->add_option("--markdown", o->markdown,
                    "Also write the median table and the recommended method's comparisons as Markdown "
                    "tables to this file (for a README or a paper)");
    return [o]() -> int {
        const std::string missions = !o->missionsDir.empty()                       ? o->missionsDir
                                     : std::filesystem::exists("missions/AB.json") ? std::string("missions")
                                                                                   : DTF_BUNDLED_MISSIONS;
        core::ResultsTable table;
        try {
            table = core::ResultsTable::load(o->folders, missions);
            if (!o->missions.empty()) {
                table = table.only(o->missions);
            }
        } catch (const core::ResultsError& e) {
            std::cerr << "dtf report: " << e.what() << "\n";
            return 2;
        }
        for (const std::string& w : table.warnings()) {
            std::cerr << "dtf report: warning: " << w << "\n";
        }
        const core::ExperimentReport report(table);
        // Atomically: a report that fails leaves the table that was there, never half of a new one.
        const auto write = [](const std::string& file, const char* option, const auto& text) {
            if (file.empty()) {
                return true;
            }
            try {
                base::AtomicFile::writeAll(file, text());
                return true;
            } catch (const std::exception& e) {
                std::cerr << "dtf report: " << option << ": " << e.what() << "\n";
                return false;
            }
        };
        if (!write(o->csv, "--csv", [&] { return table.csv(); }) ||
            !write(o->markdown, "--markdown", [&] { return report.markdown(); })) {
            return 2;
        }
        std::cout << report.medianTable() << "\n" << report.costTable();
        std::cout << "# " << table.designs().size() << " designs of " << table.missions().size()
                  << " missions\n";
        return 0;
    };
}

} // namespace dtf::app

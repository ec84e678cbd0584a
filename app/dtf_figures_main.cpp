// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf-figures: the figures of an experiment, without a display (`dtf figures` runs this program, so that
// `dtf` itself links no Qt). Exit status 0 on success, 2 on bad input, 1 otherwise.
#include "ui/plots/ExperimentFigures.h"
#include "ui/plots/FigureExport.h"

#include <CLI/CLI.hpp>
#include <QApplication>
#include <QSize>

#include <cstdio>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{
        "The figures of an experiment (dtf experiment): L2 box-plots, weight heat-maps, d1-d2 scatter plots "
        "and convergence, each with its data as CSV",
        "dtf figures"};
    std::vector<std::string> results;
    std::string out, formats = "pdf,svg,png", size = "1200x800";
    std::string missions = std::filesystem::exists("missions/AB.json") ? "missions" : DTF_BUNDLED_MISSIONS;
    app.add_option("--results", results,
                   "The experiment folder, any folder of run folders, or an experiment's results.json; "
                   "several folders (the option again) make one table")
        ->required();
    app.add_option("--out", out, "The folder to write the figures into (created when missing)")->required();
    app.add_option("--format", formats, "Comma-separated: pdf, svg, png (the CSV data always)")
        ->capture_default_str();
    app.add_option("--png-size", size, "Pixel size of the PNG figures, WIDTHxHEIGHT")->capture_default_str();
    std::vector<std::string> only;
    app.add_option("--missions", only, "Only these missions, e.g. EA,BA (by their labels)")->delimiter(',');
    app.add_option("--missions-dir", missions,
                   "The bundled missions: a design of another mission of a bundled name is labelled "
                   "\"NAME (edited k)\" (default: the bundled missions)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {
            return app.exit(e);
        }
        std::cerr << "dtf figures: " << e.what() << " (see dtf figures --help)\n";
        return 2;
    }
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 20000 || h > 20000) {
        std::cerr << "dtf figures: --png-size: expected WIDTHxHEIGHT (16 to 20000 pixels), got '" << size
                  << "'\n";
        return 2;
    }
    int mask = 0;
    try {
        mask = dtf::ui::FigureExport::parseFormats(QString::fromStdString(formats));
    } catch (const std::exception& e) {
        std::cerr << "dtf figures: --format: " << e.what() << "\n";
        return 2;
    }
    dtf::core::ResultsTable table;
    try {
        table = dtf::core::ResultsTable::load(results, missions);
        if (!only.empty()) {
            table = table.only(only);
        }
    } catch (const std::exception& e) {
        std::cerr << "dtf figures: " << e.what() << "\n";
        return 2;
    }
    for (const std::string& warning : table.warnings()) {
        std::cerr << "dtf figures: warning: " << warning << "\n";
    }
    qputenv("QT_QPA_PLATFORM", "offscreen"); // no display needed, whatever the environment says
    int qtArgc = 1;
    QApplication qt(qtArgc, argv);
    try {
        const QStringList files =
            dtf::ui::ExperimentFigures::exportAll(table, QString::fromStdString(out), mask, QSize(w, h));
        std::cout << "wrote " << files.size() << " files to " << out << " (" << table.designs().size()
                  << " designs, " << table.missions().size() << " missions)\n";
    } catch (const std::exception& e) {
        std::cerr << "dtf figures: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's figures: box-plot statistics with notches, the results file reader, what each figure draws, and
// that every figure exports to PNG (of the size asked), PDF (on a page of print size) and SVG that parse,
// with its CSV; DTF-2SO's lines stay visible under DTF-2SO-seq's; hovering a point names it; a notch that
// passes its box says why.

#include "core/experiment/ResultsTable.h"
#include "core/features/FeatureMap.h"
#include "core/mission/Mission.h"
#include "ui/plots/BudgetCurve.h"
#include "ui/plots/ConvergencePlot.h"
#include "ui/plots/DistanceScatter.h"
#include "ui/plots/ExperimentFigures.h"
#include "ui/plots/FigureExport.h"
#include "ui/plots/L2BoxPlot.h"
#include "ui/plots/NotchedBoxPlot.h"
#include "ui/plots/WeightHeatMap.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFontMetrics>
#include <QImage>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QToolTip>
#include <QXmlStreamReader>

#include <cmath>

using namespace dtf;
using core::BoxStatistics;
using core::ResultsTable;

namespace {

/// A results file as dtf experiment writes it: 2 missions x (mo, 2so, manual) x 5 designs, with weights
/// that favour feature 45 (left triangle) in sub-mission 1 and feature 25 (right triangle) in sub-mission 2.
nlohmann::json syntheticResults() {
    nlohmann::json designs = nlohmann::json::array();
    for (const std::string mission : {"DE", "AB"}) {
        for (const std::string method : {"mo", "2so", "manual"}) {
            for (int n = 1; n <= 5; ++n) {
                const double base = method == "mo" ? 3.0 : method == "2so" ? 2.0 : 4.0;
                std::vector<double> w1(80, 0.0), w2(80, 0.0);
                w1[44] = 0.8 + 0.01 * n;
                w1[24] = -0.4;
                w2[24] = 0.9;
                w2[44] = -0.3;
                nlohmann::json its = nlohmann::json::array();
                nlohmann::json best = nlohmann::json::array();
                if (method == "mo") {
                    its.push_back({{"loop", 1},
                                   {"iteration", 0},
                                   {"weights", nlohmann::json::array()},
                                   {"margins", nlohmann::json::array()},
                                   {"distances", {3.0, 3.1}},
                                   {"l2", 4.3}});
                    its.push_back({{"loop", 1},
                                   {"iteration", 1},
                                   {"weights", {w1, w2}},
                                   {"margins", {2.0, 1.9}},
                                   {"distances", {2.5, 2.4}},
                                   {"l2", 3.5}});
                    best.push_back({{"loop", 1}, {"iteration", 1}});
                } else if (method == "2so") {
                    for (int loop = 1; loop <= 2; ++loop) {
                        its.push_back({{"loop", loop},
                                       {"iteration", 0},
                                       {"weights", nlohmann::json::array()},
                                       {"margins", nlohmann::json::array()},
                                       {"distances", {3.0}},
                                       {"l2", 3.0}});
                        its.push_back({{"loop", loop},
                                       {"iteration", 1},
                                       {"weights", {loop == 1 ? w1 : w2}},
                                       {"margins", {1.5}},
                                       {"distances", {1.4}},
                                       {"l2", 1.4}});
                        best.push_back({{"loop", loop},
                                        {"iteration", loop == 1 ? 1 : 0}}); // loop 2 kept its random start
                    }
                }
                const double d1 = base + 0.1 * n, d2 = base - 0.05 * n;
                designs.push_back(
                    {{"mission", mission},
                     {"method", method},
                     {"design", n},
                     {"folder", "runs/" + mission + "/" + method + "/design-" + std::to_string(n)},
                     {"score",
                      {{"distances", {d1, d2}},
                       {"l2", std::hypot(d1, d2)},
                       {"runs", 10},
                       {"subMissions", {mission.substr(0, 1), mission.substr(1, 1)}}}},
                     {"best", best},
                     {"iterations", its}});
            }
        }
    }
    return {{"protocol", {{"protocol", "synthetic"}}}, {"designs", designs}};
}

/// A results table of one mission EA with the given designs: (method, design, l2, iterations' L2 per loop).
struct Design {
    std::string method;
    int design;
    double l2;
    std::vector<std::vector<double>> loops; ///< the L2 of each iteration, per loop
};
ResultsTable tableOf(const std::vector<Design>& designs) {
    nlohmann::json list = nlohmann::json::array();
    for (const Design& d : designs) {
        nlohmann::json its = nlohmann::json::array();
        for (std::size_t loop = 0; loop < d.loops.size(); ++loop) {
            for (std::size_t i = 0; i < d.loops[loop].size(); ++i) {
                its.push_back({{"loop", loop + 1},
                               {"iteration", i},
                               {"weights", nlohmann::json::array()},
                               {"margins", nlohmann::json::array()},
                               {"distances", {d.loops[loop][i]}},
                               {"l2", d.loops[loop][i]}});
            }
        }
        list.push_back({{"mission", "EA"},
                        {"method", d.method},
                        {"design", d.design},
                        {"folder", "runs/EA/" + d.method + "/design-" + std::to_string(d.design)},
                        {"score", {{"distances", {d.l2 * 0.6, d.l2 * 0.8}}, {"l2", d.l2}, {"runs", 10}}},
                        {"best", nlohmann::json::array()},
                        {"iterations", its}});
    }
    return ResultsTable::fromJson({{"protocol", {{"protocol", "synthetic"}}}, {"designs", list}},
                                  "results.json");
}

/// The figure of that name among an experiment's figures.
ui::Figure* figureNamed(std::vector<ui::ExperimentFigures::Item>& items, const QString& name) {
    for (auto& item : items) {
        if (item.name == name) {
            return item.figure.get();
        }
    }
    return nullptr;
}

/// Pixels of `image` within `radius` of `at` whose colour is within 60 (per channel) of `c`.
int pixelsNear(const QImage& image, QPoint at, int radius, QColor c) {
    int n = 0;
    for (int y = at.y() - radius; y <= at.y() + radius; ++y) {
        for (int x = at.x() - radius; x <= at.x() + radius; ++x) {
            if (!image.rect().contains(x, y)) {
                continue;
            }
            const QColor p = image.pixelColor(x, y);
            if (std::abs(p.red() - c.red()) < 60 && std::abs(p.green() - c.green()) < 60 &&
                std::abs(p.blue() - c.blue()) < 60) {
                ++n;
            }
        }
    }
    return n;
}

/// The tooltip the figure shows with the mouse resting at `at` (widget pixels), through the real events.
QString hover(QWidget& w, QPoint at) {
    // The last tooltip gone first: it keeps its text while it fades.
    QToolTip::hideText();
    QElapsedTimer gone;
    gone.start();
    while (!QToolTip::text().isEmpty() && gone.elapsed() < 3000) {
        QTest::qWait(50);
    }
    // Qt shows tooltips in the active window.
    w.window()->activateWindow();
    if (!QTest::qWaitForWindowActive(w.window())) {
        return QStringLiteral("<window not active>");
    }
    QTest::mouseMove(&w, at);
    // Qt shows a tooltip after the mouse rested; the figure answers the QHelpEvent that follows.
    QTest::qWait(50);
    QTest::mouseMove(&w, at + QPoint(1, 0));
    QTest::mouseMove(&w, at);
    QElapsedTimer t;
    t.start();
    while (QToolTip::text().isEmpty() && t.elapsed() < 3000) {
        QTest::qWait(50);
    }
    return QToolTip::text();
}

/// The page of a PDF's first MediaBox, in points.
QSizeF pdfPage(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("/MediaBox\\s*\\[\\s*0\\s+0\\s+([0-9.]+)\\s+([0-9.]+)"))
            .match(QString::fromLatin1(f.readAll()));
    return m.hasMatch() ? QSizeF(m.captured(1).toDouble(), m.captured(2).toDouble()) : QSizeF();
}

/// The table's variant of a method (a table of old results has one per method).
core::DesignVariant variantOf(const ResultsTable& r, core::DesignMethod m) {
    for (const core::DesignVariant& v : r.variants()) {
        if (v.method == m) {
            return v;
        }
    }
    return {m, false, {}};
}

/// A PDF whose header, trailer and cross-reference offset are where the format puts them.
bool pdfParses(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return false;
    }
    const QByteArray pdf = f.readAll();
    const qsizetype start = pdf.lastIndexOf("startxref");
    if (!pdf.startsWith("%PDF-1.") || !pdf.trimmed().endsWith("%%EOF") || start < 0) {
        return false;
    }
    const qsizetype offset = pdf.mid(start + 9).trimmed().split('\n').value(0).trimmed().toLongLong();
    return offset > 0 && offset < pdf.size() && pdf.mid(offset, 4) == "xref";
}

bool svgParses(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return false;
    }
    QXmlStreamReader xml(&f);
    bool root = false;
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement && !root) {
            root = xml.name() == QLatin1String("svg");
            if (!root) {
                return false;
            }
        }
    }
    return root && !xml.hasError() && QSvgRenderer(path).isValid();
}

} // namespace

class TestFigures : public QObject {
    Q_OBJECT

private slots:
    void boxStatisticsAsGgplotComputesThem() {
        // R: quantile(c(1, 2, 3, 4, 100), type = 7) -> 2, 3, 4; 100 is beyond 4 + 1.5 * 2.
        const BoxStatistics s = BoxStatistics::of({4.0, 100.0, 1.0, 3.0, 2.0});
        QCOMPARE(s.n, 5);
        QCOMPARE(s.q1, 2.0);
        QCOMPARE(s.median, 3.0);
        QCOMPARE(s.q3, 4.0);
        QCOMPARE(s.lowerWhisker, 1.0);
        QCOMPARE(s.upperWhisker, 4.0);
        QCOMPARE(s.outliers, std::vector<double>{100.0});
        QVERIFY(std::abs(s.notchHigh - (3.0 + 1.58 * 2.0 / std::sqrt(5.0))) < 1e-12);
        QVERIFY(std::abs(s.notchLow - (3.0 - 1.58 * 2.0 / std::sqrt(5.0))) < 1e-12);
        // Interpolated quartiles: quantile(1:10, c(.25, .5, .75)) = 3.25, 5.5, 7.75.
        const BoxStatistics t = BoxStatistics::of({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
        QCOMPARE(t.q1, 3.25);
        QCOMPARE(t.median, 5.5);
        QCOMPARE(t.q3, 7.75);
        QVERIFY(t.outliers.empty());
    }

    void resultsFileIsReadAndItsErrorsNameTheField() {
        const ResultsTable r = ResultsTable::fromJson(syntheticResults(), "results.json");
        QCOMPARE(r.designs().size(), std::size_t{30});
        QCOMPARE(r.missions(), (std::vector<std::string>{"AB", "DE"})); // the paper's order
        QCOMPARE(r.variants().size(), std::size_t{3});
        QCOMPARE(r.l2("DE", variantOf(r, core::DesignMethod::TwoSo)).size(), std::size_t{5});
        // DTF-2SO's second loop kept its initial random controller: its last learned weights stand for it.
        const auto kept = r.designs("DE", variantOf(r, core::DesignMethod::TwoSo))[0]->keptWeights();
        QCOMPARE(kept.size(), std::size_t{2});
        QCOMPARE(kept[1][24], 0.9);
        QVERIFY(r.designs("DE", variantOf(r, core::DesignMethod::Manual))[0]->keptWeights().empty());

        nlohmann::json bad = syntheticResults();
        bad["designs"][7]["method"] = "nope";
        try {
            (void)ResultsTable::fromJson(bad, "x/results.json");
            QFAIL("accepted an unknown method");
        } catch (const core::ResultsError& e) {
            QVERIFY2(
                QString::fromUtf8(e.what()).contains(QStringLiteral("x/results.json: /designs/7/method")),
                e.what());
        }
        bad = syntheticResults();
        bad["designs"][3]["score"].erase("l2");
        try {
            (void)ResultsTable::fromJson(bad, "results.json");
            QFAIL("accepted a design without a score");
        } catch (const core::ResultsError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("/designs/3")), e.what());
            // the JSON library's internal code stays out of what users read.
            QVERIFY2(!QString::fromUtf8(e.what()).contains(QStringLiteral("[json.exception")), e.what());
        }
        // A syntax error: the file, the position and the problem, no library code.
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("results.json"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"designs\": [\n  {\"mission\": }\n]}\n");
        f.close();
        try {
            (void)ResultsTable::load(file.toStdString());
            QFAIL("accepted a syntax error");
        } catch (const core::ResultsError& e) {
            const QString what = QString::fromUtf8(e.what());
            QVERIFY2(what.contains(QStringLiteral("results.json: not valid JSON (parse error at line 2")) &&
                         !what.contains(QStringLiteral("[json.exception")),
                     e.what());
        }
    }

    void budgetsAreVariantsAndDrawTheirCurve() {
        // Designs of one method at two race budgets are two variants, never one box; the mission gets a
        // budget curve: the median at each budget, its quartiles as a bar.
        nlohmann::json designs = nlohmann::json::array();
        for (const auto& [budget, base] : {std::pair{2500LL, 2.0}, std::pair{10000LL, 1.5}}) {
            for (int n = 1; n <= 4; ++n) {
                nlohmann::json b = nlohmann::json::object();
                core::DesignBudget{4, budget, 0, 10, 10}.writeTo(b);
                designs.push_back({{"mission", "EA"},
                                   {"method", "2so"},
                                   {"design", n},
                                   {"warmStart", false},
                                   {"budget", b},
                                   {"folder", ""},
                                   {"score", {{"distances", {base, 0.1 * n}}, {"l2", base + 0.1 * n}}},
                                   {"best", nlohmann::json::array()},
                                   {"iterations", nlohmann::json::array()},
                                   {"cost", nullptr}});
            }
        }
        const nlohmann::json j = {{"format", "dtf-experiment-results"},
                                  {"version", 2},
                                  {"missions",
                                   {{{"label", "EA"},
                                     {"name", "EA"},
                                     {"identity", "x"},
                                     {"featureLabels", nlohmann::json::array()}}}},
                                  {"warnings", nlohmann::json::array()},
                                  {"designs", designs}};
        const ResultsTable r = ResultsTable::fromJson(j, "results.json");
        QCOMPARE(r.variants().size(), std::size_t{2});
        QCOMPARE(r.label(r.variants()[1]), std::string("DTF-2SO (4 x 10,000)"));
        QCOMPARE(r.key(r.variants()[0]), std::string("2so+4x2500"));
        QVERIFY(ui::BudgetCurve::applies(r, "EA"));
        ui::BudgetCurve curve(r, "EA");
        QCOMPARE(curve.graphCount(), 1);
        QCOMPARE(curve.graph(0)->data()->size(), 2);
        QCOMPARE(curve.graph(0)->data()->at(0)->key, 2500.0);
        QCOMPARE(curve.graph(0)->data()->at(1)->value, BoxStatistics::of(r.l2("EA", r.variants()[1])).median);
        QCOMPARE(curve.csv().count('\n'), 1 + 2);
        bool listed = false;
        for (const auto& item : ui::ExperimentFigures::build(r)) {
            listed = listed || item.name == QStringLiteral("budget-EA");
        }
        QVERIFY(listed);
        ui::L2BoxPlot plot(r);
        QVERIFY(plot.boxes(r.variants()[0]) != plot.boxes(r.variants()[1]));
    }

    void boxPlotDrawsANotchedBoxPerMissionAndMethod() {
        const ResultsTable r = ResultsTable::fromJson(syntheticResults(), "results.json");
        ui::L2BoxPlot plot(r);
        ui::NotchedBoxPlot* mo = plot.boxes(core::DesignMethod::Mo);
        QVERIFY(mo != nullptr);
        QCOMPARE(mo->data()->size(), 2); // AB and DE
        const double key = mo->data()->at(0)->key;
        const BoxStatistics s = BoxStatistics::of(r.l2("AB", variantOf(r, core::DesignMethod::Mo)));
        QCOMPARE(mo->data()->at(0)->median, s.median);
        QCOMPARE(mo->notch(key).first, s.notchLow);
        QCOMPARE(mo->notch(key).second, s.notchHigh);
        QVERIFY(plot.csv().startsWith(QStringLiteral("mission,method,n,")));
        QCOMPARE(plot.csv().count('\n'), 1 + 6);
    }

    void heatMapShowsTheMeanKeptWeights() {
        const ResultsTable r = ResultsTable::fromJson(syntheticResults(), "results.json");
        const auto labels = core::FeatureMap::labels(core::Mission::paperTemplate().floor, 20);
        ui::WeightHeatMap map(r, "DE", labels);
        QCOMPARE(map.rows().size(),
                 std::size_t{4});            // MO w1, w2; 2SO w1, w2 (the manual baseline learns none)
        const auto& top = map.rows().back(); // drawn at the top: DTF-MO w1
        QVERIFY(top.first.contains(QStringLiteral("DTF-MO")) && top.first.contains(QStringLiteral("w1")));
        QVERIFY(std::abs(top.second[44] - 0.83) < 1e-12); // the mean of 0.81 ... 0.85
        QCOMPARE(map.map()->data()->cell(44, 3), top.second[44]);
        // Symmetric about zero, so that white means zero.
        const QCPRange range = map.map()->dataRange();
        QCOMPARE(range.lower, -range.upper);
        QVERIFY(map.csv().contains(QStringLiteral("left triangle 5")));
    }

    void everyFigureExportsToEveryFormat() {
        const ResultsTable r = ResultsTable::fromJson(syntheticResults(), "results.json");
        QTemporaryDir dir;
        const QStringList files = ui::ExperimentFigures::exportAll(
            r, dir.path(), ui::FigureExport::parseFormats(QStringLiteral("png,pdf,svg")), QSize(640, 480));
        // The box-plot, and per mission the heat-map, the scatter plot and the convergence: 7 figures x 4
        // files.
        QCOMPARE(files.size(), 28);
        for (const QString& f : files) {
            QVERIFY2(!QFile::exists(f + QStringLiteral(".part")), qPrintable(f));
            if (f.endsWith(QLatin1String(".png"))) {
                const QImage image(f);
                QCOMPARE(image.size(), QSize(640, 480));
            } else if (f.endsWith(QLatin1String(".pdf"))) {
                QVERIFY2(pdfParses(f), qPrintable(f));
            } else if (f.endsWith(QLatin1String(".svg"))) {
                QVERIFY2(svgParses(f), qPrintable(f));
            } else {
                QFile csv(f);
                QVERIFY(csv.open(QIODevice::ReadOnly));
                QVERIFY(csv.readAll().count('\n') >= 2);
            }
        }
        QVERIFY(files.contains(dir.filePath(QStringLiteral("weights-DE.svg"))));
        QVERIFY(files.contains(dir.filePath(QStringLiteral("scatter-AB.csv"))));
        // An unknown format is refused by name.
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ui::FigureExport::parseFormats(QStringLiteral("png,gif")));
    }

    void convergencePlotFollowsIterations() {
        ui::ConvergencePlot plot;
        plot.reset(QStringLiteral("DTF-MO on DE"));
        // empty, it shows a line saying so, and no ticks (no lone "0" axis).
        QVERIFY(plot.showsPlaceholder());
        QVERIFY(!plot.xAxis->tickLabels() && !plot.yAxis->tickLabels() && !plot.xAxis->ticks());
        core::IterationRecord it;
        it.loop = 1;
        it.iteration = 1;
        it.distances = {2.0, 3.0};
        it.margins = {1.0, 1.5};
        it.l2 = std::hypot(2.0, 3.0);
        plot.addIteration(it);
        QVERIFY(!plot.showsPlaceholder());
        QVERIFY(plot.xAxis->tickLabels() && plot.yAxis->tickLabels());
        plot.addIteration(it);
        QCOMPARE(plot.iterationCount(), 2);
        QCOMPARE(plot.graph(0)->data()->size(), 2);         // L2
        QCOMPARE(plot.graph(2)->data()->at(1)->value, 3.0); // d2
        QCOMPARE(plot.csv().count('\n'), 3);
        // The whole y label where it fits upright, a short one where the axis is too short for it.
        const QString full = QStringLiteral("distance in feature space");
        plot.resize(600, 400);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.replot();
        QCOMPARE(plot.yAxis->label(), full);
        plot.resize(600, 140);
        plot.replot();
        QCOMPARE(plot.yAxis->label(), QStringLiteral("distance"));
        QVERIFY(QFontMetrics(plot.yAxis->labelFont()).horizontalAdvance(full) >
                plot.yAxis->axisRect()->height());
    }

    void pdfHasAPrintPageOfItsOwn() {
        // The PNG's pixels do not make the PDF's page: a 1200 x 800 figure prints 180 mm wide, its shape
        // kept.
        const ResultsTable r = ResultsTable::fromJson(syntheticResults(), "results.json");
        ui::L2BoxPlot plot(r);
        QTemporaryDir dir;
        const QStringList files =
            ui::FigureExport::write(plot, dir.filePath(QStringLiteral("box")),
                                    ui::FigureExport::Png | ui::FigureExport::Pdf, QSize(1200, 800));
        QCOMPARE(QImage(dir.filePath(QStringLiteral("box.png"))).size(), QSize(1200, 800));
        QVERIFY(pdfParses(dir.filePath(QStringLiteral("box.pdf"))));
        const QSizeF page = pdfPage(dir.filePath(QStringLiteral("box.pdf")));
        const double width = 180.0 / 25.4 * 72.0; // 510.2 pt
        QVERIFY2(std::abs(page.width() - width) < 2.0 && std::abs(page.height() - width * 800 / 1200) < 2.0,
                 qPrintable(QStringLiteral("%1 x %2").arg(page.width()).arg(page.height())));
    }

    void dtf2soLinesStayVisibleUnderTheSeqOnes() {
        // DTF-2SO-seq's first loop is DTF-2SO's, point for point: both must show where they coincide.
        const std::vector<double> loop1{3.0, 2.0, 1.5, 1.2}, loop2{2.5, 2.0, 1.0, 0.8};
        const ResultsTable r =
            tableOf({{"2so", 1, 1.3, {loop1, loop2}}, {"2so-seq", 1, 1.1, {loop1, {2.0, 1.5, 0.9, 0.7}}}});
        auto items = ui::ExperimentFigures::build(r);
        ui::Figure* f = figureNamed(items, QStringLiteral("convergence-EA"));
        QVERIFY(f != nullptr);
        f->resize(900, 600);
        f->show();
        QVERIFY(QTest::qWaitForWindowExposed(f));
        f->replot();
        const QImage image = f->toPixmap(f->width(), f->height()).toImage();
        const QColor two = ui::methodColour(core::DesignMethod::TwoSo);
        const QColor seq = ui::methodColour(core::DesignMethod::TwoSoSeq);
        // Midway between iterations 1 and 2 of loop 1, away from the markers: both colours on the line (drawn
        // the same, DTF-2SO's showed 4 pixels here, its anti-aliased edge).
        const QPoint mid(qRound(f->xAxis->coordToPixel(1.5)), qRound(f->yAxis->coordToPixel(1.75)));
        const int twoSeen = pixelsNear(image, mid, 4, two), seqSeen = pixelsNear(image, mid, 4, seq);
        qInfo("at the midpoint of loop 1: %d px of DTF-2SO's colour, %d of DTF-2SO-seq's", twoSeen, seqSeen);
        QVERIFY2(twoSeen >= 15 && seqSeen >= 5,
                 qPrintable(QStringLiteral("DTF-2SO %1 px, DTF-2SO-seq %2 px").arg(twoSeen).arg(seqSeen)));
        // The legend says which is which.
        QStringList names;
        for (int i = 0; i < f->legend->itemCount(); ++i) {
            if (auto* item = qobject_cast<QCPPlottableLegendItem*>(f->legend->item(i))) {
                names << item->plottable()->name();
            }
        }
        QVERIFY2(names.join('|').contains(QStringLiteral("DTF-2SO (wide line)")) &&
                     names.join('|').contains(QStringLiteral("DTF-2SO-seq (dashed")),
                 qPrintable(names.join('|')));
    }

    void hoveringAPointNamesIt() {
        // The scatter, the convergence and the box plot's outlier: the mouse resting on a point shows its
        // mission, method, design and value.
        const ResultsTable r = ResultsTable::fromJson(syntheticResults(), "results.json");
        ui::DistanceScatter scatter(r, "DE");
        scatter.resize(800, 600);
        scatter.show();
        QVERIFY(QTest::qWaitForWindowExposed(&scatter));
        scatter.replot();
        const core::DesignRecord* d = r.designs("DE", variantOf(r, core::DesignMethod::TwoSo))[2];
        const QPoint at(qRound(scatter.xAxis->coordToPixel(d->distances[0])),
                        qRound(scatter.yAxis->coordToPixel(d->distances[1])));
        const QString tip = hover(scatter, at);
        QVERIFY2(tip.contains(QStringLiteral("mission DE")) && tip.contains(QStringLiteral("DTF-2SO")) &&
                     tip.contains(QStringLiteral("design %1").arg(d->design)) &&
                     tip.contains(QString::number(d->l2, 'f', 3)),
                 qPrintable(tip));
        // Nowhere near a point: no tooltip.
        QVERIFY(hover(scatter, QPoint(scatter.width() - 5, scatter.height() - 5)).isEmpty());
        scatter.hide(); // the mouse goes to the window shown on top

        auto items = ui::ExperimentFigures::build(r);
        ui::Figure* conv = figureNamed(items, QStringLiteral("convergence-AB"));
        QVERIFY(conv != nullptr);
        conv->resize(800, 600);
        conv->show();
        QVERIFY(QTest::qWaitForWindowExposed(conv));
        conv->replot();
        // DTF-MO's designs: iteration 1 at step 1 with L2 3.5.
        const QPoint convAt(qRound(conv->xAxis->coordToPixel(1.0)), qRound(conv->yAxis->coordToPixel(3.5)));
        const QString convTip = hover(*conv, convAt);
        QVERIFY2(convTip.contains(QStringLiteral("mission AB")) &&
                     convTip.contains(QStringLiteral("DTF-MO")) &&
                     convTip.contains(QStringLiteral("design")) && convTip.contains(QStringLiteral("3.5")),
                 qPrintable(convTip));
        conv->hide(); // the mouse goes to the window shown on top

        const ResultsTable outlier = tableOf({{"mo", 1, 1.0, {}},
                                              {"mo", 2, 1.1, {}},
                                              {"mo", 3, 1.2, {}},
                                              {"mo", 4, 1.3, {}},
                                              {"mo", 5, 1.15, {}},
                                              {"mo", 6, 4.0, {}}});
        ui::L2BoxPlot box(outlier);
        box.resize(800, 600);
        box.show();
        QVERIFY(QTest::qWaitForWindowExposed(&box));
        box.replot();
        const double key = box.boxes(core::DesignMethod::Mo)->data()->at(0)->key;
        QCOMPARE(box.boxes(core::DesignMethod::Mo)->data()->at(0)->outliers.size(), 1);
        const QString boxTip =
            hover(box, QPoint(qRound(box.xAxis->coordToPixel(key)), qRound(box.yAxis->coordToPixel(4.0))));
        QVERIFY2(boxTip.contains(QStringLiteral("mission EA")) && boxTip.contains(QStringLiteral("DTF-MO")) &&
                     boxTip.contains(QStringLiteral("design 6")) && boxTip.contains(QStringLiteral("4.000")),
                 qPrintable(boxTip));
    }

    void notchesPastTheBoxSayWhy() {
        // Three designs: the notch (1.58 IQR / sqrt(3)) reaches past the hinges, and the figure says why.
        const auto says = [](const ui::L2BoxPlot& plot) {
            for (int i = 0; i < plot.plotLayout()->elementCount(); ++i) {
                if (auto* t = qobject_cast<QCPTextElement*>(plot.plotLayout()->elementAt(i));
                    t != nullptr && t->text().contains(QStringLiteral("too few designs"))) {
                    return t->text();
                }
            }
            return QString();
        };
        const ResultsTable three = tableOf({{"mo", 1, 1.0, {}}, {"mo", 2, 1.4, {}}, {"mo", 3, 2.0, {}}});
        ui::L2BoxPlot plot(three);
        const BoxStatistics s = BoxStatistics::of({1.0, 1.4, 2.0});
        QVERIFY(s.notchLow < s.q1 || s.notchHigh > s.q3);
        QVERIFY2(says(plot).startsWith(QStringLiteral("Notches wider than the box: too few designs")),
                 qPrintable(says(plot)));
        // Thirty designs spread evenly: the notches stay inside, and nothing is said.
        std::vector<Design> many;
        for (int n = 1; n <= 30; ++n) {
            many.push_back({"mo", n, 1.0 + 0.1 * n, {}});
        }
        ui::L2BoxPlot quiet(tableOf(many));
        QVERIFY2(says(quiet).isEmpty(), qPrintable(says(quiet)));
    }
};

QTEST_MAIN(TestFigures)
#include "tst_figures.moc"

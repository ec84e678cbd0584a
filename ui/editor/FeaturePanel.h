// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>
#include <QWidget>

#include <string>
#include <vector>

class QCustomPlot;
class QCPBars;
class QLabel;
class QTimer;

namespace dtf::ui {

class MissionDocument;

/// Live feedback on the demonstration being edited: its feature vector phi (core/features/FeatureMap.h) as a
/// bar chart, one colour per floor patch and one for the nearest-peer distances, and its distance in
/// feature space to each other demonstration of the sub-mission beside their mean distance to one another,
/// so a user sees whether the demonstrations agree.
class FeaturePanel : public QWidget {
    Q_OBJECT
public:
    explicit FeaturePanel(QWidget* parent = nullptr);

    void setDocument(MissionDocument* document);
    void showDemonstration(int sub, int demo);

    /// What is shown, for tests: phi of the demonstration and its distance to each other demonstration, and
    /// the names of the bars' groups (a patch each, then the nearest peers).
    const std::vector<double>& features() const { return features_; }
    QStringList groupNames() const;
    const std::vector<double>& distances() const { return distances_; }
    QString distanceText() const;

private:
    void refresh();
    /// Shows the distance line: at once, and then at most every kDistanceLineMs while it keeps changing, the
    /// last one always shown. A word-wrapped label's size follows its text, and each new text lays the whole
    /// window out and paints it again; at every mouse move of a drag that was most of the move's cost
    /// (bench/editor).
    void showDistanceLine(const QString& text);
    static constexpr int kDistanceLineMs = 100;

    MissionDocument* document_ = nullptr;
    int sub_ = 0, demo_ = -1;
    QCustomPlot* plot_;
    std::vector<QCPBars*> bars_;
    std::vector<std::string> groupLabels_; // the bars' names, one per patch and the nearest peers
    QLabel* distanceLabel_;
    QTimer* distanceTimer_;
    QString distanceText_; // the newest, shown or about to be
    std::vector<double> features_, distances_;
};

} // namespace dtf::ui

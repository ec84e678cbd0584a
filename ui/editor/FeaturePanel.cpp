// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/FeaturePanel.h"

#include "core/features/FeatureMap.h"
#include "ui/document/MissionDocument.h"

#include <QLabel>
#include <QTimer>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace dtf::ui {

namespace {
/// One colour per group of 20 features: the patches in order, then the nearest-peer distances.
QColor groupColour(std::size_t group, std::size_t groups) {
    static const QColor palette[] = {QColor(78, 121, 167), QColor(225, 87, 89),   QColor(242, 142, 43),
                                     QColor(89, 161, 79),  QColor(176, 122, 161), QColor(118, 183, 178)};
    return group + 1 == groups ? QColor(120, 120, 120) : palette[group % 6];
}
} // namespace

FeaturePanel::FeaturePanel(QWidget* parent)
    : QWidget(parent), plot_(new QCustomPlot(this)), distanceLabel_(new QLabel(this)),
      distanceTimer_(new QTimer(this)) {
    distanceTimer_->setSingleShot(true);
    distanceTimer_->setInterval(kDistanceLineMs);
    connect(distanceTimer_, &QTimer::timeout, this, [this] {
        if (distanceLabel_->text() != distanceText_) {
            distanceLabel_->setText(distanceText_);
            distanceTimer_->start();
        }
    });
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    plot_->setMinimumHeight(150);
    setMaximumHeight(300);
    plot_->yAxis->setRange(0.0, 1.05);
    plot_->yAxis->setLabel(QStringLiteral("φ"));
    plot_->xAxis->setLabel(tr("feature"));
    // The legend beside the axes, not over them: every bar may reach 1.
    plot_->legend->setVisible(true);
    plot_->legend->setFont(QFont(font().family(), 8));
    plot_->legend->setBorderPen(Qt::NoPen);
    plot_->plotLayout()->addElement(0, 1, plot_->legend);
    plot_->plotLayout()->setColumnStretchFactor(1, 0.001);
    layout->addWidget(plot_, 1);
    distanceLabel_->setWordWrap(true);
    distanceLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(distanceLabel_);
    // Room for the chart and three lines of distances: a splitter squeezing it further drew them over each
    // other.
    setMinimumHeight(plot_->minimumHeight() + 3 * fontMetrics().lineSpacing() + 16);
}

void FeaturePanel::setDocument(MissionDocument* document) {
    if (document_ != nullptr) {
        disconnect(document_, nullptr, this, nullptr);
    }
    document_ = document;
    demo_ = -1;
    if (document_ != nullptr) {
        connect(document_, &MissionDocument::robotsChanged, this, [this](int sub, int) {
            if (sub == sub_) {
                refresh();
            }
        });
        connect(document_, &MissionDocument::demonstrationsChanged, this, [this](int sub, int) {
            if (sub == sub_) {
                refresh();
            }
        });
        // The patches are the features' landmarks: a patch moved, added, renamed or removed changes them.
        connect(document_, &MissionDocument::floorChanged, this, [this] { refresh(); });
        connect(document_, &QObject::destroyed, this, [this] {
            document_ = nullptr;
            refresh();
        });
    }
    refresh();
}

void FeaturePanel::showDemonstration(int sub, int demo) {
    sub_ = sub;
    demo_ = demo;
    refresh();
}

QStringList FeaturePanel::groupNames() const {
    QStringList out;
    for (const QCPBars* b : bars_) {
        out << b->name();
    }
    return out;
}

QString FeaturePanel::distanceText() const {
    return distanceText_;
}

void FeaturePanel::showDistanceLine(const QString& text) {
    distanceText_ = text;
    if (!distanceTimer_->isActive()) {
        if (distanceLabel_->text() != text) {
            distanceLabel_->setText(text);
        }
        distanceTimer_->start();
    }
}

void FeaturePanel::refresh() {
    features_.clear();
    distances_.clear();
    const bool valid = document_ != nullptr && sub_ >= 0 && sub_ < document_->subMissionCount() &&
                       demo_ >= 0 && demo_ < document_->demonstrationCount(sub_);
    const auto& patches = document_ != nullptr ? document_->mission().floor : std::vector<sim::FloorPatch>{};
    const std::size_t groups = patches.size() + 1;
    const std::vector<std::string> labels = core::FeatureMap::labels(patches, 1);
    if (bars_.size() != groups || labels != groupLabels_) {
        plot_->clearPlottables();
        bars_.clear();
        groupLabels_ = labels;
        for (std::size_t g = 0; g < groups; ++g) {
            auto* bars = new QCPBars(plot_->xAxis, plot_->yAxis);
            bars->setWidth(0.8);
            bars->setPen(Qt::NoPen);
            bars->setBrush(groupColour(g, groups));
            QString name = QString::fromStdString(g < labels.size() ? labels[g] : std::string());
            name.chop(2); // "white disc 1" -> "white disc"
            bars->setName(name);
            bars_.push_back(bars);
        }
    }
    if (!valid) {
        for (QCPBars* b : bars_) {
            b->data()->clear();
        }
        showDistanceLine(tr("No demonstration selected."));
        plot_->replot();
        return;
    }
    const auto& robots = document_->robots(sub_, demo_);
    features_ = core::FeatureMap::of(robots, patches);
    const std::size_t perGroup = robots.size();
    for (std::size_t g = 0; g < groups; ++g) {
        QVector<double> keys, values;
        for (std::size_t i = 0; i < perGroup; ++i) {
            const std::size_t k = g * perGroup + i;
            keys << static_cast<double>(k + 1);
            values << features_[k];
        }
        bars_[g]->setData(keys, values, true);
    }
    plot_->xAxis->setRange(0.0, static_cast<double>(features_.size()) + 1.0);

    // Distances to the other demonstrations, and how far apart those are from one another.
    const int n = document_->demonstrationCount(sub_);
    std::vector<std::vector<double>> phi(static_cast<std::size_t>(n));
    for (int d = 0; d < n; ++d) {
        phi[static_cast<std::size_t>(d)] =
            d == demo_ ? features_ : core::FeatureMap::of(document_->robots(sub_, d), patches);
    }
    QStringList parts;
    double sum = 0.0;
    for (int d = 0; d < n; ++d) {
        if (d == demo_) {
            continue;
        }
        const double dist = core::featureDistance(features_, phi[static_cast<std::size_t>(d)]);
        distances_.push_back(dist);
        sum += dist;
        parts << tr("#%1: %2").arg(d + 1).arg(dist, 0, 'f', 2);
    }
    double others = 0.0;
    int pairs = 0;
    for (int a = 0; a < n; ++a) {
        for (int b = a + 1; b < n; ++b) {
            if (a != demo_ && b != demo_) {
                others +=
                    core::featureDistance(phi[static_cast<std::size_t>(a)], phi[static_cast<std::size_t>(b)]);
                ++pairs;
            }
        }
    }
    if (distances_.empty()) {
        showDistanceLine(tr("Distance in feature space: this is the only demonstration of the sub-mission."));
    } else {
        const double mean = sum / static_cast<double>(distances_.size());
        QString text = tr("Distance in feature space to the other demonstrations: %1; mean %2")
                           .arg(parts.join(QStringLiteral(", ")))
                           .arg(mean, 0, 'f', 2);
        if (pairs > 0) {
            const double typical = others / pairs;
            text += tr(" (they are %1 apart from one another on average%2)")
                        .arg(typical, 0, 'f', 2)
                        .arg(mean > 1.5 * typical ? tr(": this one disagrees with them") : QString());
        }
        showDistanceLine(text);
    }
    plot_->replot(QCustomPlot::rpQueuedReplot); // once per event loop turn, however many edits
}

} // namespace dtf::ui

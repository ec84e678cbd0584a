// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/Figure.h"

#include <QHelpEvent>
#include <QToolTip>

namespace dtf::ui {

using core::DesignMethod;

namespace {
/// How near the mouse must be to a point to name it, in pixels.
constexpr double kTipRadius = 8.0;
} // namespace

void Figure::addPointTip(double x, double y, const QString& text, QCPAxis* keyAxis, QCPAxis* valueAxis) {
    tips_.push_back(
        {keyAxis != nullptr ? keyAxis : xAxis, valueAxis != nullptr ? valueAxis : yAxis, x, y, text});
}

void Figure::addAreaTip(QCPRange x, QCPRange y, const QString& text) {
    areaTips_.push_back({x, y, text});
}

void Figure::clearTips() {
    tips_.clear();
    areaTips_.clear();
}

QString Figure::toolTipAt(const QPointF& pos) const {
    const Tip* nearest = nullptr;
    double best = kTipRadius * kTipRadius;
    for (const Tip& t : tips_) {
        const QPointF p(t.keyAxis->coordToPixel(t.x), t.valueAxis->coordToPixel(t.y));
        const double d2 = QPointF::dotProduct(p - pos, p - pos);
        if (d2 <= best) {
            best = d2;
            nearest = &t;
        }
    }
    if (nearest != nullptr) {
        return nearest->text;
    }
    if (!axisRect()->rect().contains(pos.toPoint())) {
        return {};
    }
    const double x = xAxis->pixelToCoord(pos.x()), y = yAxis->pixelToCoord(pos.y());
    for (const AreaTip& a : areaTips_) {
        if (a.x.contains(x) && a.y.contains(y)) {
            return a.text;
        }
    }
    return {};
}

bool Figure::event(QEvent* e) {
    if (e->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(e);
        const QString text = toolTipAt(help->pos());
        if (text.isEmpty()) {
            QToolTip::hideText();
            e->ignore();
        } else {
            QToolTip::showText(help->globalPos(), text, this);
        }
        return true;
    }
    return QCustomPlot::event(e);
}

void Figure::setTitle(const QString& title) {
    title_ = title;
    if (plotLayout()->rowCount() < 2 ||
        qobject_cast<QCPTextElement*>(plotLayout()->element(0, 0)) == nullptr) {
        plotLayout()->insertRow(0);
        plotLayout()->addElement(0, 0,
                                 new QCPTextElement(this, title, QFont(font().family(), 11, QFont::Bold)));
    } else {
        static_cast<QCPTextElement*>(plotLayout()->element(0, 0))->setText(title);
    }
}

QColor methodColour(DesignMethod m) {
    switch (m) {
    case DesignMethod::Mo:
        return QColor(31, 119, 180);
    case DesignMethod::TwoSo:
        return QColor(255, 127, 14);
    case DesignMethod::MoRank:
        return QColor(44, 160, 44);
    case DesignMethod::Manual:
        return QColor(127, 127, 127);
    case DesignMethod::TwoSoSeq:
        return QColor(214, 39, 40);
    }
    return Qt::black;
}

QCPScatterStyle::ScatterShape methodMarker(DesignMethod m) {
    switch (m) {
    case DesignMethod::Mo:
        return QCPScatterStyle::ssCircle;
    case DesignMethod::TwoSo:
        return QCPScatterStyle::ssTriangle;
    case DesignMethod::MoRank:
        return QCPScatterStyle::ssDiamond;
    case DesignMethod::Manual:
        return QCPScatterStyle::ssSquare;
    case DesignMethod::TwoSoSeq:
        return QCPScatterStyle::ssStar;
    }
    return QCPScatterStyle::ssDisc;
}

QColor variantColour(const core::DesignVariant& v) {
    const QColor c = methodColour(v.method);
    if (!v.warmStart) {
        return c;
    }
    // Another hue, as saturated: a warm start is another way of designing, not a shade of the cold one.
    return QColor::fromHsv((c.hsvHue() + 300) % 360, c.hsvSaturation(), std::min(255, c.value() + 20));
}

QCPScatterStyle::ScatterShape variantMarker(const core::DesignVariant& v) {
    return v.warmStart ? QCPScatterStyle::ssCrossCircle : methodMarker(v.method);
}

QString methodName(DesignMethod m) {
    return QString::fromUtf8(core::methodLabel(m).data(),
                             static_cast<qsizetype>(core::methodLabel(m).size()));
}

QString csvField(const QString& s) {
    if (!s.contains(',') && !s.contains('"') && !s.contains('\n')) {
        return s;
    }
    QString q = s;
    q.replace('"', QStringLiteral("\"\""));
    return '"' + q + '"';
}

} // namespace dtf::ui

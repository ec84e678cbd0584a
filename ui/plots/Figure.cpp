// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/Figure.h"

namespace dtf::ui {

using core::DesignMethod;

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

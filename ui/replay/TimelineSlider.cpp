// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/replay/TimelineSlider.h"

#include <QProxyStyle>

namespace dtf::ui {

namespace {
/// The application's style, but the left button sets the slider where it is pressed (QSlider asks the
/// style which buttons do; most styles answer none, some the middle button).
class AbsoluteClickStyle : public QProxyStyle {
public:
    int styleHint(StyleHint hint, const QStyleOption* option, const QWidget* widget,
                  QStyleHintReturn* returnData) const override {
        if (hint == QStyle::SH_Slider_AbsoluteSetButtons) {
            return Qt::LeftButton;
        }
        return QProxyStyle::styleHint(hint, option, widget, returnData);
    }
};
} // namespace

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
    auto* proxy = new AbsoluteClickStyle;
    proxy->setParent(this); // a widget does not own the style it is given
    setStyle(proxy);
}

} // namespace dtf::ui

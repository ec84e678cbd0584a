// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>

class QListWidget;
class QTextBrowser;

namespace dtf::ui {

/// Help > User guide: the README's walk-through with its screenshots, read from the program's own
/// resources (so it opens offline and matches the build), with its sections listed beside it.
class UserGuide : public QDialog {
    Q_OBJECT
public:
    explicit UserGuide(QWidget* parent = nullptr);

    /// Scrolls to the section whose heading starts with `heading`; false when there is none.
    bool showSection(const QString& heading);
    /// The headings of the guide, in order.
    QStringList sections() const;
    QTextBrowser* browser() const { return text_; }

    /// The heading the guide opens at: the walk-through of the desktop program.
    static QString startSection();

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    /// Screenshots at most as wide as the page, so the text never needs a horizontal scroll bar.
    void fitImages();

    QListWidget* contents_;
    QTextBrowser* text_;
};

} // namespace dtf::ui

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/document/FileDialogs.h"

#include "ui/document/StudioSettings.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>

namespace dtf::ui::FileDialogs {

QString startFolder(const QString& fallback) {
    const QString last = settings::lastFolder.get();
    return !last.isEmpty() && QFileInfo(last).isDir() ? last : fallback;
}

void remember(const QString& chosen, bool isFolder) {
    if (!chosen.isEmpty()) {
        settings::lastFolder.set(isFolder ? QDir(chosen).absolutePath() : QFileInfo(chosen).absolutePath());
    }
}

QString openFile(QWidget* parent, const QString& caption, const QString& fallback, const QString& filter) {
    const QString p = QFileDialog::getOpenFileName(parent, caption, startFolder(fallback), filter);
    remember(p, false);
    return p;
}

QString saveFile(QWidget* parent, const QString& caption, const QString& fallback, const QString& filter,
                 const QString& suggested) {
    QString start = startFolder(fallback);
    if (!suggested.isEmpty()) {
        const QFileInfo s(suggested);
        start = s.isAbsolute() ? suggested : QDir(start).filePath(suggested);
    }
    const QString p = QFileDialog::getSaveFileName(parent, caption, start, filter);
    remember(p, false);
    return p;
}

QString folder(QWidget* parent, const QString& caption, const QString& fallback) {
    const QString d = QFileDialog::getExistingDirectory(parent, caption, startFolder(fallback));
    remember(d, true);
    return d;
}

} // namespace dtf::ui::FileDialogs

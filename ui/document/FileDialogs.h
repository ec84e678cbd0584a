// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

class QWidget;

namespace dtf::ui {

/// The program's file dialogs: each opens in the last folder the user chose a file or folder in (kept in
/// the settings across sessions), or in `fallback` the first time, and remembers where the user went.
namespace FileDialogs {
QString openFile(QWidget* parent, const QString& caption, const QString& fallback, const QString& filter);
/// `suggested`: a file name or path to propose (its folder wins over the last one when it has one).
QString saveFile(QWidget* parent, const QString& caption, const QString& fallback, const QString& filter,
                 const QString& suggested = {});
QString folder(QWidget* parent, const QString& caption, const QString& fallback);

/// Where the next dialog opens: the last folder used, else `fallback`.
QString startFolder(const QString& fallback);
/// Records the folder of a chosen file (or a chosen folder itself).
void remember(const QString& chosen, bool isFolder);
} // namespace FileDialogs

} // namespace dtf::ui

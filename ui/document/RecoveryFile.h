// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace dtf::ui {

/// The autosave of an unsaved document, kept apart from the user's file so that a crash or a kill never
/// costs more than the last few seconds of work and never touches the saved file. One file per running
/// program (named by its process id) in the application's data folder, under recovery/:
///
///     {"format": "dtf-recovery", "version": "1.0", "pid": 4242, "savedAt": "2026-12-13T20:10:00Z",
///      "originalPath": "/home/me/AB.json", "mission": {a dtf-mission document}}
///
/// Written atomically. Removed when the document is saved or closed on purpose; left behind by a crash,
/// and offered on the next start by pending().
class RecoveryFile {
public:
    /// The folder (created when needed): QStandardPaths' AppDataLocation + "/recovery".
    static QString folder();

    /// This program's recovery file.
    RecoveryFile();
    QString path() const { return path_; }

    /// Writes the mission; throws std::runtime_error naming the file when it cannot.
    void write(const core::Mission& mission, const QString& originalPath) const;
    void remove() const;
    bool exists() const;

    /// A recovery file left by a program that is no longer running.
    struct Pending {
        QString path;
        QString originalPath; ///< empty for a mission never saved
        QString savedAt;
        core::Mission mission;
    };
    /// Every such file, newest first. Files that cannot be read are skipped and listed in `unreadable`.
    static std::vector<Pending> pending(QStringList* unreadable = nullptr);

private:
    QString path_;
};

} // namespace dtf::ui

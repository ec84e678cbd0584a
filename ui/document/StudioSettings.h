// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSettings>
#include <QString>
#include <QVariant>

namespace dtf::ui {

/// One typed entry of the program's settings (QSettings with the application's name): a key and the value
/// it has until set. Declared once below, so that a key is never spelled twice.
template <typename T>
struct Setting {
    const char* key;
    T defaultValue;

    T get() const {
        return QSettings().value(QLatin1String(key), QVariant::fromValue(defaultValue)).template value<T>();
    }
    void set(const T& value) const { QSettings().setValue(QLatin1String(key), QVariant::fromValue(value)); }
};

namespace settings {
inline const Setting<QByteArray> mainWindowGeometry{"mainWindow/geometry", {}};
inline const Setting<QByteArray> mainWindowState{"mainWindow/state", {}};
inline const Setting<QString> lastMission{"session/lastMission", {}};
inline const Setting<QStringList> recentFiles{"files/recent", {}};
/// The folder of the last file or folder chosen in a file dialog (FileDialogs opens there).
inline const Setting<QString> lastFolder{"files/lastFolder", {}};
/// Where the runs started here go (default: the application's data folder + /runs).
inline const Setting<QString> runsFolder{"runs/folder", {}};
inline const Setting<bool> showOtherSubMission{"editor/showOtherSubMission", false};
/// Quiet time after the last edit before the recovery file is written.
inline const Setting<int> autosaveDelayMs{"editor/autosaveDelayMs", 3000};
/// The run panel's design settings as last used or left (core::DesignSettings' JSON, without mission
/// paths), and its threads: a restart shows them, not the paper's budget.
inline const Setting<QString> lastDesignSettings{"runs/lastDesignSettings", {}};
inline const Setting<int> lastDesignThreads{"runs/lastDesignThreads", 0};
/// The runs that were running or queued when the run panel last stopped: offered for resuming at start.
inline const Setting<QStringList> interruptedRuns{"runs/interrupted", {}};
/// How many seeds "Evaluate…" scores a run on.
inline const Setting<int> evaluationSeeds{"runs/evaluationSeeds", 100};
} // namespace settings

} // namespace dtf::ui

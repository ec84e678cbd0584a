// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignSettings.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace dtf::ui {

/// The form of a design's settings: method, the budget (with the smoke, quick and paper presets), seed and
/// threads. It knows nothing of missions: the run panel adds the mission's paths.
class DesignSettingsForm : public QWidget {
    Q_OBJECT
public:
    explicit DesignSettingsForm(QWidget* parent = nullptr);

    /// Method, budget and seed as shown (mission paths empty).
    core::DesignSettings settings() const;
    void setSettings(const core::DesignSettings& s);
    int threads() const;
    void setThreads(int threads);
    /// Shows one of core::DesignBudget::names()' budgets; unknown names are ignored.
    void applyPreset(const QString& name);
    /// Disables a method that cannot design for the mission, with why in its tooltip (an empty reason enables
    /// it again); when it was chosen, the recommended method is chosen instead.
    void setUnavailable(core::DesignMethod method, const QString& reason);
    /// Why a method is disabled; empty when it is not.
    QString unavailable(core::DesignMethod method) const;
    /// The method list, for tests.
    QComboBox* methodBox() const { return method_; }

signals:
    /// A setting shown changed (by the user or by setSettings).
    void changed();

private:
    QComboBox* method_;
    QCheckBox* warmStart_;
    QSpinBox *iterations_, *budget_, *raceIterations_, *seed_, *threads_, *estimationRuns_, *scoreRuns_;
};

} // namespace dtf::ui

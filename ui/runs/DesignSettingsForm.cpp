// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/DesignSettingsForm.h"

#include "core/design/DesignBudget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardItemModel>

#include <algorithm>
#include <thread>

namespace dtf::ui {

using core::DesignMethod;
using core::DesignSettings;

namespace {
QSpinBox* spin(int lo, int hi, int value, const QString& tip) {
    auto* s = new QSpinBox;
    s->setRange(lo, hi);
    s->setValue(value);
    s->setGroupSeparatorShown(true);
    s->setToolTip(tip);
    return s;
}
} // namespace

DesignSettingsForm::DesignSettingsForm(QWidget* parent) : QWidget(parent), method_(new QComboBox) {
    // The recommended method first and chosen; the paper's and the others one click away.
    const core::RecommendedMethod recommended = core::recommendedMethod();
    method_->addItem(
        tr("%1 (recommended)").arg(QString::fromUtf8(core::methodLabel(recommended.method).data())),
        static_cast<int>(recommended.method));
    for (DesignMethod m : core::allMethods()) {
        if (m != recommended.method) {
            method_->addItem(QString::fromUtf8(core::methodLabel(m).data()), static_cast<int>(m));
        }
    }
    iterations_ = spin(1, 100, 15, tr("Apprenticeship-learning iterations, each one Iterated F-race"));
    budget_ = spin(1, 100'000'000, 100'000, tr("Experiments (simulations) per race"));
    raceIterations_ = spin(0, 100, 0, tr("irace's nbIterations; 0: irace's default for the space"));
    raceIterations_->setSpecialValueText(tr("irace's default"));
    seed_ = spin(0, 2'000'000'000, 1, tr("The same seed gives the same design, on any number of threads"));
    threads_ = spin(1, 4096, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
                    tr("Simulations in parallel"));
    estimationRuns_ = spin(1, 1000, 10, tr("Simulations per estimate of the feature means"));
    scoreRuns_ = spin(1, 1000, 10, tr("Fresh-seed simulations that score the final controller"));
    warmStart_ = new QCheckBox(tr("Warm start"));
    warmStart_->setToolTip(tr("Each race after a loop's first starts from the elites of the race before it"));
    // The manual baseline races nothing; each racing method starts as the program recommends it (the
    // paper's methods race as the paper's irace did), and the box says otherwise when ticked.
    const auto racing = [this, recommended] {
        const auto m = static_cast<DesignMethod>(method_->currentData().toInt());
        warmStart_->setEnabled(m != DesignMethod::Manual);
        warmStart_->setChecked(m == recommended.method && recommended.warmStart);
    };
    connect(method_, &QComboBox::currentIndexChanged, this, racing);
    racing();

    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    form->addRow(tr("Method:"), method_);
    form->addRow(QString(), warmStart_);
    form->addRow(tr("Iterations:"), iterations_);
    form->addRow(tr("Budget per race:"), budget_);
    form->addRow(tr("Race iterations:"), raceIterations_);
    form->addRow(tr("Seed:"), seed_);
    form->addRow(tr("Threads:"), threads_);
    form->addRow(tr("Estimation runs:"), estimationRuns_);
    form->addRow(tr("Score runs:"), scoreRuns_);
    auto* presets = new QHBoxLayout;
    for (const char* name : {"smoke", "quick", "paper"}) {
        auto* b = new QPushButton(QString::fromLatin1(name));
        b->setToolTip(tr("The budgets of the %1 protocol").arg(QString::fromLatin1(name)));
        connect(b, &QPushButton::clicked, this, [this, name] { applyPreset(QString::fromLatin1(name)); });
        presets->addWidget(b);
    }
    form->addRow(tr("Presets:"), presets);
    for (QSpinBox* s :
         {iterations_, budget_, raceIterations_, seed_, threads_, estimationRuns_, scoreRuns_}) {
        connect(s, &QSpinBox::valueChanged, this, &DesignSettingsForm::changed);
    }
    connect(method_, &QComboBox::currentIndexChanged, this, &DesignSettingsForm::changed);
    connect(warmStart_, &QCheckBox::toggled, this, &DesignSettingsForm::changed);
}

DesignSettings DesignSettingsForm::settings() const {
    DesignSettings s;
    s.method = static_cast<DesignMethod>(method_->currentData().toInt());
    s.budget.iterations = iterations_->value();
    s.budget.experimentsPerRace = budget_->value();
    s.budget.raceIterations = raceIterations_->value();
    s.seed = static_cast<std::uint64_t>(seed_->value());
    s.budget.estimationRuns = estimationRuns_->value();
    s.budget.scoreRuns = scoreRuns_->value();
    s.warmStart = warmStart_->isEnabled() && warmStart_->isChecked();
    return s;
}

void DesignSettingsForm::setSettings(const DesignSettings& s) {
    method_->setCurrentIndex(method_->findData(static_cast<int>(s.method)));
    iterations_->setValue(s.budget.iterations);
    budget_->setValue(static_cast<int>(s.budget.experimentsPerRace));
    raceIterations_->setValue(s.budget.raceIterations);
    seed_->setValue(static_cast<int>(s.seed));
    estimationRuns_->setValue(s.budget.estimationRuns);
    scoreRuns_->setValue(s.budget.scoreRuns);
    warmStart_->setChecked(s.warmStart);
}

int DesignSettingsForm::threads() const {
    return threads_->value();
}

void DesignSettingsForm::setThreads(int threads) {
    threads_->setValue(threads);
}

void DesignSettingsForm::setUnavailable(DesignMethod method, const QString& reason) {
    const int row = method_->findData(static_cast<int>(method));
    auto* model = qobject_cast<QStandardItemModel*>(method_->model());
    if (row < 0 || model == nullptr) {
        return;
    }
    QStandardItem* item = model->item(row);
    item->setEnabled(reason.isEmpty());
    item->setToolTip(reason);
    item->setData(reason, Qt::UserRole + 1);
    if (!reason.isEmpty() && method_->currentIndex() == row) {
        method_->setCurrentIndex(0); // the recommended method, first in the list
    }
}

QString DesignSettingsForm::unavailable(DesignMethod method) const {
    const int row = method_->findData(static_cast<int>(method));
    return row < 0 ? QString() : method_->itemData(row, Qt::UserRole + 1).toString();
}

void DesignSettingsForm::applyPreset(const QString& name) {
    const auto budget = core::DesignBudget::named(name.toStdString());
    if (!budget) {
        return;
    }
    DesignSettings s = settings();
    s.budget = *budget;
    setSettings(s);
}

} // namespace dtf::ui

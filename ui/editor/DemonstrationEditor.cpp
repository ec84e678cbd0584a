// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/DemonstrationEditor.h"

#include "base/RandomGenerator.h"
#include "core/mission/Mission.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/AddRemoveDemonstration.h"
#include "ui/editor/ArenaPanel.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/FeaturePanel.h"
#include "ui/editor/MoveRobots.h"
#include "ui/editor/ReorderDemonstration.h"
#include "ui/editor/WallTimeline.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QScrollArea>
#include <QSplitter>
#include <QTabBar>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <stdexcept>

namespace dtf::ui {

DemonstrationEditor::DemonstrationEditor(QWidget* parent)
    : QWidget(parent), scene_(new ArenaScene(this)), view_(new ArenaView(scene_)),
      features_(new FeaturePanel), timeline_(new WallTimeline), arena_(new ArenaPanel(scene_, timeline_)),
      modes_(new QTabWidget), tabs_(new QTabBar), list_(new QListWidget) {
    createActions();

    auto* side = new QWidget;
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(4, 4, 4, 4);
    tabs_->setExpanding(false);
    sideLayout->addWidget(tabs_);
    list_->setMinimumWidth(190);
    list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list_->setTextElideMode(Qt::ElideRight);
    sideLayout->addWidget(list_, 1);
    const auto buttonRow = [&](std::initializer_list<QAction*> actions) {
        auto* row = new QHBoxLayout;
        for (QAction* a : actions) {
            auto* b = new QToolButton;
            b->setDefaultAction(a);
            b->setToolButtonStyle(Qt::ToolButtonTextOnly);
            b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
            row->addWidget(b);
        }
        sideLayout->addLayout(row);
    };
    buttonRow({actions_.addEmpty, actions_.addRandom, actions_.addCopy});
    buttonRow({actions_.remove, actions_.moveUp, actions_.moveDown});
    buttonRow({actions_.mirrorLeftRight, actions_.mirrorUpDown});
    buttonRow({actions_.scatterDisc, actions_.scatterPolygon});
    buttonRow({actions_.showGhosts});

    // The arena mode's page: long, so it scrolls.
    auto* arenaScroll = new QScrollArea;
    arenaScroll->setWidget(arena_);
    arenaScroll->setWidgetResizable(true);
    arenaScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    arenaScroll->setFrameShape(QFrame::NoFrame);
    arenaScroll->setMinimumWidth(arena_->sizeHint().width() + 16);
    modes_->addTab(side, tr("Demonstrations"));
    modes_->addTab(arenaScroll, tr("Arena"));
    modes_->setTabToolTip(1, tr("The arena: floor patches, walls over time, start, sub-missions"));
    connect(modes_, &QTabWidget::currentChanged, this, [this](int page) { setArenaMode(page == 1); });

    auto* arenaColumn = new QWidget;
    auto* arenaColumnLayout = new QVBoxLayout(arenaColumn);
    arenaColumnLayout->setContentsMargins(0, 0, 0, 0);
    arenaColumnLayout->setSpacing(2);
    arenaColumnLayout->addWidget(view_, 1);
    arenaColumnLayout->addWidget(timeline_);
    timeline_->hide();
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(arenaColumn);
    right->addWidget(features_);
    right->setStretchFactor(0, 4);
    right->setStretchFactor(1, 1);
    right->setSizes({640, 200});
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(modes_);
    split->addWidget(right);
    split->setStretchFactor(1, 1);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split);

    connect(tabs_, &QTabBar::currentChanged, this, [this](int sub) {
        if (!updating_ && sub >= 0) {
            setCurrent(sub, document_ != nullptr && document_->demonstrationCount(sub) > 0 ? 0 : -1);
        }
    });
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!updating_) {
            setCurrent(sub_, row);
        }
    });
    connect(scene_, &ArenaScene::statusMessage, this, [this](const QString& t) { emit statusMessage(t, 0); });
    connect(arena_, &ArenaPanel::statusMessage, this, &DemonstrationEditor::statusMessage);
    connect(scene_, &ArenaScene::regionDrawn, this, [this](const core::Region& r) {
        if (scene_->mode() != ArenaScene::Mode::Demonstrations) {
            return; // a patch or start region of the arena mode
        }
        scene_->setTool(ArenaScene::Tool::Select);
        actions_.scatterDisc->setChecked(false);
        actions_.scatterPolygon->setChecked(false);
        scatterIn(r);
    });
    connect(scene_, &QGraphicsScene::selectionChanged, this, [this] {
        const std::size_t n = scene_->selectedRobots().size();
        if (n > 1) {
            emit statusMessage(tr("%1 robots selected").arg(n), 3000);
        }
    });
    updateActions();
}

DemonstrationEditor::~DemonstrationEditor() = default;

void DemonstrationEditor::createActions() {
    const auto make = [this](const QString& text, const QString& tip, auto slot) {
        auto* a = new QAction(text, this);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    actions_.addEmpty = make(tr("New"), tr("Add a demonstration with the robots in a grid at the centre"),
                             [this] { addEmptyDemonstration(); });
    actions_.addEmpty->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    actions_.addRandom = make(tr("Random"), tr("Add a demonstration with the robots at random in the arena"),
                              [this] { addRandomDemonstration(); });
    actions_.addCopy = make(tr("Copy"), tr("Add a copy of the selected demonstration"),
                            [this] { addCopyOfDemonstration(); });
    actions_.addCopy->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    actions_.remove =
        make(tr("Remove"), tr("Remove the selected demonstration"), [this] { removeDemonstration(); });
    actions_.moveUp =
        make(tr("Up"), tr("Move the selected demonstration up the list"), [this] { moveDemonstration(-1); });
    actions_.moveDown = make(tr("Down"), tr("Move the selected demonstration down the list"),
                             [this] { moveDemonstration(+1); });
    actions_.mirrorLeftRight = make(tr("Mirror ↔"), tr("Mirror the demonstration left to right"),
                                    [this] { mirror(core::MirrorAxis::LeftRight); });
    actions_.mirrorLeftRight->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    actions_.mirrorUpDown = make(tr("Mirror ↕"), tr("Mirror the demonstration top to bottom"),
                                 [this] { mirror(core::MirrorAxis::UpDown); });
    actions_.mirrorUpDown->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    actions_.scatterDisc =
        make(tr("Scatter in disc"), tr("Draw a disc and scatter the 20 robots in it"), [this](bool on) {
            actions_.scatterPolygon->setChecked(false);
            scene_->setTool(on ? ArenaScene::Tool::DrawDisc : ArenaScene::Tool::Select);
        });
    actions_.scatterDisc->setCheckable(true);
    actions_.scatterPolygon =
        make(tr("Scatter in polygon"), tr("Draw a polygon and scatter the 20 robots in it"), [this](bool on) {
            actions_.scatterDisc->setChecked(false);
            scene_->setTool(on ? ArenaScene::Tool::DrawPolygon : ArenaScene::Tool::Select);
        });
    actions_.scatterPolygon->setCheckable(true);
    actions_.showGhosts =
        make(tr("Show other sub-mission"), tr("Show the demonstrations of the other sub-mission faintly"),
             [this](bool on) { scene_->setGhostsVisible(on); });
    actions_.showGhosts->setCheckable(true);
    actions_.showGhosts->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
    actions_.selectAll = make(tr("Select all robots"), tr("Select the 20 robots"), [this] {
        std::vector<int> all;
        for (int i = 0; document_ != nullptr && demo_ >= 0 &&
                        i < static_cast<int>(document_->robots(sub_, demo_).size());
             ++i) {
            all.push_back(i);
        }
        scene_->selectRobots(all);
    });
    actions_.selectAll->setShortcut(QKeySequence::SelectAll);
}

void DemonstrationEditor::setDocument(MissionDocument* document) {
    if (document_ != nullptr) {
        disconnect(document_, nullptr, this, nullptr);
    }
    document_ = document;
    scene_->setDocument(document);
    features_->setDocument(document);
    arena_->setDocument(document);
    scene_->setMode(arenaMode() ? ArenaScene::Mode::Arena : ArenaScene::Mode::Demonstrations);
    if (document_ != nullptr) {
        connect(document_, &MissionDocument::demonstrationsChanged, this,
                [this](int sub, int current) { setCurrent(sub, current); });
        connect(document_, &MissionDocument::subMissionsChanged, this, [this] {
            rebuildTabs();
            const int sub = std::min(sub_, document_->subMissionCount() - 1);
            setCurrent(sub, demo_ >= 0 && demo_ < document_->demonstrationCount(sub) ? demo_ : 0);
        });
        connect(document_, &QObject::destroyed, this, [this] {
            document_ = nullptr;
            rebuildTabs();
        });
    }
    rebuildTabs();
    setCurrent(0, document_ != nullptr && document_->subMissionCount() > 0 &&
                          document_->demonstrationCount(0) > 0
                      ? 0
                      : -1);
    view_->fitToWindow();
}

void DemonstrationEditor::rebuildTabs() {
    updating_ = true;
    while (tabs_->count() > 0) {
        tabs_->removeTab(0);
    }
    if (document_ != nullptr) {
        for (const core::SubMission& s : document_->mission().subMissions) {
            const int i = tabs_->addTab(tr("Sub-mission %1").arg(QString::fromStdString(s.label)));
            tabs_->setTabToolTip(i, QString::fromStdString(s.description));
        }
    }
    updating_ = false;
}

void DemonstrationEditor::rebuildList() {
    updating_ = true;
    list_->clear();
    if (document_ != nullptr && sub_ < document_->subMissionCount()) {
        const auto& demos = document_->mission().subMissions[static_cast<std::size_t>(sub_)].demonstrations;
        for (std::size_t d = 0; d < demos.size(); ++d) {
            QString note = QString::fromStdString(demos[d].note);
            if (note.size() > 40) {
                note = note.left(38) + QStringLiteral("…");
            }
            auto* item = new QListWidgetItem(tr("Demonstration %1").arg(d + 1) +
                                             (note.isEmpty() ? QString() : QStringLiteral("\n  ") + note));
            item->setToolTip(QString::fromStdString(demos[d].note));
            list_->addItem(item);
        }
    }
    list_->setCurrentRow(demo_);
    updating_ = false;
}

void DemonstrationEditor::setCurrent(int sub, int demo) {
    if (document_ == nullptr || sub < 0 || sub >= document_->subMissionCount()) {
        sub_ = 0;
        demo_ = -1;
    } else {
        sub_ = sub;
        demo_ = demo >= 0 && demo < document_->demonstrationCount(sub) ? demo : -1;
    }
    updating_ = true;
    tabs_->setCurrentIndex(document_ != nullptr ? sub_ : -1);
    updating_ = false;
    rebuildList();
    scene_->showDemonstration(sub_, demo_);
    features_->showDemonstration(sub_, demo_);
    updateActions();
    emit currentChanged(sub_, demo_);
}

void DemonstrationEditor::setEditingActive(bool active) {
    active_ = active;
    arena_->setEnabled(active && document_ != nullptr);
    updateActions();
}

void DemonstrationEditor::setArenaMode(bool on) {
    if (modes_->currentIndex() != (on ? 1 : 0)) {
        modes_->setCurrentIndex(on ? 1 : 0); // comes back here through currentChanged
        return;
    }
    for (QAction* a : {actions_.scatterDisc, actions_.scatterPolygon}) {
        a->setChecked(false);
    }
    scene_->setMode(on ? ArenaScene::Mode::Arena : ArenaScene::Mode::Demonstrations);
    timeline_->setVisible(on);
    updateActions();
    if (on) {
        scene_->setTime(timeline_->time());
        emit statusMessage(
            tr("Arena: click a patch, the start region or a wall block; drag to move, the handles "
               "to shape; the timeline sets the time the walls are drawn at"),
            0);
    } else {
        emit currentChanged(sub_, demo_); // the walls of the sub-mission shown, as before
    }
}

bool DemonstrationEditor::arenaMode() const {
    return modes_->currentIndex() == 1;
}

void DemonstrationEditor::updateActions() {
    // The demonstrations' edits act in their own mode only: in the arena mode the mouse is the arena's.
    const bool hasDoc = active_ && !arenaMode() && document_ != nullptr && document_->subMissionCount() > 0;
    const bool hasDemo = hasDoc && demo_ >= 0;
    const int n = hasDoc ? document_->demonstrationCount(sub_) : 0;
    for (QAction* a : {actions_.addEmpty, actions_.addRandom, actions_.showGhosts}) {
        a->setEnabled(hasDoc);
    }
    for (QAction* a : {actions_.addCopy, actions_.remove, actions_.mirrorLeftRight, actions_.mirrorUpDown,
                       actions_.scatterDisc, actions_.scatterPolygon, actions_.selectAll}) {
        a->setEnabled(hasDemo);
    }
    actions_.moveUp->setEnabled(hasDemo && demo_ > 0);
    actions_.moveDown->setEnabled(hasDemo && demo_ + 1 < n);
}

void DemonstrationEditor::addEmptyDemonstration() {
    if (document_ == nullptr) {
        return;
    }
    core::Demonstration d{core::centredGrid(core::Mission::kRobots), "drawn in DTF Studio"};
    const int at = document_->demonstrationCount(sub_);
    document_->undoStack()->push(new AddDemonstration(document_, sub_, at, d, tr("New demonstration")));
}

std::vector<sim::Vec2> DemonstrationEditor::randomLayout(const core::Region& region) {
    base::RandomGenerator rng(seed_++);
    return core::scattered(document_->arena(), region, core::Mission::kRobots, rng);
}

void DemonstrationEditor::addRandomDemonstration() {
    if (document_ == nullptr) {
        return;
    }
    core::Region arena;
    arena.polygon = document_->arena().vertices();
    core::Demonstration d{randomLayout(arena), "random layout drawn in DTF Studio"};
    const int at = document_->demonstrationCount(sub_);
    document_->undoStack()->push(new AddDemonstration(document_, sub_, at, d, tr("Random demonstration")));
}

void DemonstrationEditor::addCopyOfDemonstration() {
    if (document_ == nullptr || demo_ < 0) {
        return;
    }
    core::Demonstration d = document_->mission()
                                .subMissions[static_cast<std::size_t>(sub_)]
                                .demonstrations[static_cast<std::size_t>(demo_)];
    d.note = "copy of demonstration " + std::to_string(demo_ + 1);
    document_->undoStack()->push(
        new AddDemonstration(document_, sub_, demo_ + 1, d, tr("Copy demonstration %1").arg(demo_ + 1)));
}

void DemonstrationEditor::removeDemonstration() {
    if (document_ != nullptr && demo_ >= 0) {
        document_->undoStack()->push(new RemoveDemonstration(document_, sub_, demo_));
    }
}

void DemonstrationEditor::moveDemonstration(int by) {
    if (document_ == nullptr || demo_ < 0) {
        return;
    }
    const int to = demo_ + by;
    if (to >= 0 && to < document_->demonstrationCount(sub_)) {
        document_->undoStack()->push(new ReorderDemonstration(document_, sub_, demo_, to));
    }
}

void DemonstrationEditor::mirror(core::MirrorAxis axis) {
    if (document_ == nullptr || demo_ < 0) {
        return;
    }
    auto after = core::mirrored(document_->robots(sub_, demo_), axis);
    document_->undoStack()->push(
        new MoveRobots(document_, sub_, demo_, std::move(after),
                       axis == core::MirrorAxis::LeftRight ? tr("Mirror left-right") : tr("Mirror up-down")));
}

void DemonstrationEditor::scatterIn(const core::Region& region) {
    if (document_ == nullptr || demo_ < 0) {
        return;
    }
    try {
        auto after = randomLayout(region);
        document_->undoStack()->push(
            new MoveRobots(document_, sub_, demo_, std::move(after),
                           region.polygon.empty() ? tr("Scatter in a disc") : tr("Scatter in a polygon")));
        emit statusMessage(tr("Scattered %1 robots").arg(core::Mission::kRobots), 3000);
    } catch (const std::invalid_argument& e) {
        emit statusMessage(tr("Cannot scatter: %1").arg(QString::fromStdString(e.what())), 0);
    }
}

} // namespace dtf::ui

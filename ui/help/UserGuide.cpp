// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/help/UserGuide.h"

#include <QAbstractTextDocumentLayout>
#include <QFile>
#include <QHBoxLayout>
#include <QImageReader>
#include <QListWidget>
#include <QScrollBar>
#include <QSplitter>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextFragment>
#include <QUrl>

#include <algorithm>
#include <vector>

namespace dtf::ui {

namespace {
// ui/CMakeLists.txt puts README.md and the screenshots it shows under this prefix, with their paths.
const QString kGuide = QStringLiteral(":/guide/README.md");
const QUrl kBase(QStringLiteral("qrc:/guide/"));
} // namespace

UserGuide::UserGuide(QWidget* parent) : QDialog(parent), contents_(new QListWidget), text_(new QTextBrowser) {
    setObjectName(QStringLiteral("userGuide"));
    setWindowTitle(tr("DTF Studio — User guide"));
    text_->setOpenExternalLinks(true);
    text_->document()->setBaseUrl(kBase);
    QFile file(kGuide);
    if (file.open(QIODevice::ReadOnly)) {
        text_->setMarkdown(QString::fromUtf8(file.readAll()));
    } else {
        text_->setPlainText(tr("The user guide is not part of this build (%1 is missing).").arg(kGuide));
    }
    for (QTextBlock b = text_->document()->begin(); b.isValid(); b = b.next()) {
        if (b.blockFormat().headingLevel() == 2) {
            contents_->addItem(b.text());
        }
    }
    connect(contents_, &QListWidget::currentTextChanged, this, [this](const QString& h) { showSection(h); });
    auto* split = new QSplitter;
    split->addWidget(contents_);
    split->addWidget(text_);
    split->setStretchFactor(1, 1);
    split->setSizes({240, 760});
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split);
    resize(1000, 700);
}

QString UserGuide::startSection() {
    return QStringLiteral("The desktop program");
}

QStringList UserGuide::sections() const {
    QStringList out;
    for (int i = 0; i < contents_->count(); ++i) {
        out << contents_->item(i)->text();
    }
    return out;
}

bool UserGuide::showSection(const QString& heading) {
    for (QTextBlock b = text_->document()->begin(); b.isValid(); b = b.next()) {
        if (b.blockFormat().headingLevel() > 0 && b.text().startsWith(heading)) {
            // The heading at the top of the page, not merely somewhere on screen.
            const QRectF box = text_->document()->documentLayout()->blockBoundingRect(b);
            text_->verticalScrollBar()->setValue(static_cast<int>(box.top()));
            const QList<QListWidgetItem*> items = contents_->findItems(b.text(), Qt::MatchExactly);
            if (!items.isEmpty()) {
                const QSignalBlocker block(contents_);
                contents_->setCurrentItem(items.first());
            }
            return true;
        }
    }
    return false;
}

void UserGuide::resizeEvent(QResizeEvent* event) {
    QDialog::resizeEvent(event);
    fitImages();
}

void UserGuide::fitImages() {
    const int page = std::max(200, text_->viewport()->width() - 24);
    // Collected first: changing a fragment's format while walking the fragments would invalidate the walk.
    std::vector<std::pair<int, QTextImageFormat>> images;
    for (QTextBlock b = text_->document()->begin(); b.isValid(); b = b.next()) {
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            if (it.fragment().charFormat().isImageFormat()) {
                images.emplace_back(it.fragment().position(), it.fragment().charFormat().toImageFormat());
            }
        }
    }
    QTextCursor cursor(text_->document());
    for (auto& [position, image] : images) {
        // The header only: the size without decoding the picture.
        const QSize natural =
            QImageReader(QLatin1Char(':') + kBase.resolved(QUrl(image.name())).path()).size();
        if (!natural.isValid()) {
            continue;
        }
        const double scale = std::min(1.0, static_cast<double>(page) / natural.width());
        image.setWidth(natural.width() * scale);
        image.setHeight(natural.height() * scale);
        cursor.setPosition(position);
        cursor.setPosition(position + 1, QTextCursor::KeepAnchor); // an image is one character
        cursor.setCharFormat(image);
    }
}

} // namespace dtf::ui

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/controller/StateDiagramLayout.h"

#include "ui/controller/StateDiagram.h"

#include <QFontMetricsF>

#include <cmath>
#include <graphviz/gvc.h>
#include <memory>
#include <stdexcept>

// Graphviz's dot layout, linked in and handed to the context as its only plug-in: no plug-ins are loaded
// from the system's configuration, so no text-layout plug-in (pango, fontconfig) either. The layout
// measures no text (the labels' rooms are given as sizes), so it needs none, and is then the same on every
// machine; Graphviz 2.43's pango plug-in also reads freed memory when a context is made again.
extern "C" {
extern gvplugin_library_t gvplugin_dot_layout_LTX_library;
}

namespace dtf::ui {

namespace {
const lt_symlist_t kPlugins[] = {{"gvplugin_dot_layout_LTX_library", &gvplugin_dot_layout_LTX_library},
                                 {nullptr, nullptr}};

constexpr double kPadding = 8.0;      // around a state's text inside its box, points
constexpr double kLabelPadding = 3.0; // around a label's text in the room dot keeps for it

/// Graphviz takes char*; these are its names and values, never changed by it.
char* c(const char* s) {
    return const_cast<char*>(s);
}

QSizeF textSize(const QFont& font, const QString& text) {
    const QFontMetricsF m(font);
    return m.boundingRect(QRectF(0, 0, 1e6, 1e6), Qt::AlignLeft | Qt::AlignTop, text).size();
}

/// Owns a Graphviz context, graph and layout for the length of a layout.
struct Graph {
    GVC_t* gvc = gvContextPlugins(kPlugins, 0);
    Agraph_t* g = agopen(c("machine"), Agdirected, nullptr);
    bool laidOut = false;
    ~Graph() {
        if (laidOut) {
            gvFreeLayout(gvc, g);
        }
        agclose(g);
        gvFreeContext(gvc);
    }
};

QPointF point(pointf p, double height) {
    return {p.x, height - p.y}; // Graphviz's y goes up
}
} // namespace

QFont StateDiagramLayout::stateFont() {
    QFont f;
    f.setPointSizeF(10.0);
    return f;
}

QFont StateDiagramLayout::labelFont() {
    QFont f;
    f.setPointSizeF(9.0);
    return f;
}

StateDiagramLayout StateDiagramLayout::of(const sim::StateMachine& machine, core::MachineRole role) {
    StateDiagramLayout out;
    Graph graph;
    Agraph_t* g = graph.g;
    agattr(g, AGRAPH, c("rankdir"), c("LR"));
    // Close together, so that a switched controller's two machines of four states fit a 1280x800 window
    // with their labels at 10 pixels; the labels' rooms keep the text apart.
    agattr(g, AGRAPH, c("nodesep"), c("0.2"));
    agattr(g, AGRAPH, c("ranksep"), c("0.25"));
    agattr(g, AGRAPH, c("forcelabels"), c("true"));
    Agsym_t* shape = agattr(g, AGNODE, c("shape"), c("box"));
    Agsym_t* fixed = agattr(g, AGNODE, c("fixedsize"), c("true"));
    Agsym_t* width = agattr(g, AGNODE, c("width"), c("1"));
    Agsym_t* height = agattr(g, AGNODE, c("height"), c("1"));
    Agsym_t* nodeLabel = agattr(g, AGNODE, c("label"), c(""));
    Agsym_t* edgeLabel = agattr(g, AGEDGE, c("label"), c(""));
    (void)shape;
    (void)fixed;
    (void)nodeLabel;

    const QFont stateFont = StateDiagramLayout::stateFont(), labelFont = StateDiagramLayout::labelFont();
    std::vector<Agnode_t*> nodes;
    for (std::size_t i = 0; i < machine.states.size(); ++i) {
        State s;
        s.text = QString::fromStdString(core::stateName(role, static_cast<int>(i))) + '\n' +
                 behaviourLabel(machine.states[i].behaviour);
        const QSizeF size = textSize(stateFont, s.text) + QSizeF(2 * kPadding, 2 * kPadding);
        s.box.setSize(size);
        out.states.push_back(s);
        Agnode_t* n = agnode(g, c(QByteArray::number(static_cast<qulonglong>(i)).constData()), 1);
        agxset(n, width, c(QByteArray::number(size.width() / 72.0, 'f', 4).constData()));
        agxset(n, height, c(QByteArray::number(size.height() / 72.0, 'f', 4).constData()));
        nodes.push_back(n);
    }
    std::vector<Agedge_t*> edges;
    for (std::size_t i = 0; i < machine.states.size(); ++i) {
        for (const sim::Transition& t : machine.states[i].transitions) {
            Transition tr;
            tr.from = static_cast<int>(i);
            tr.to = t.destination;
            tr.text = conditionLabel(t.condition);
            const QSizeF size = textSize(labelFont, tr.text) + QSizeF(2 * kLabelPadding, 2 * kLabelPadding);
            tr.label.setSize(size);
            // The label's room as an empty table of exactly the measured size: dot then keeps that much
            // clear of boxes and other labels, whatever font metrics it would guess for text.
            const QByteArray html =
                QStringLiteral(
                    "<TABLE BORDER=\"0\" CELLBORDER=\"0\" CELLSPACING=\"0\" CELLPADDING=\"0\"><TR><TD "
                    "FIXEDSIZE=\"TRUE\" WIDTH=\"%1\" HEIGHT=\"%2\"></TD></TR></TABLE>")
                    .arg(static_cast<int>(std::ceil(size.width())))
                    .arg(static_cast<int>(std::ceil(size.height())))
                    .toUtf8();
            const QByteArray key =
                QByteArray("t") + QByteArray::number(static_cast<qulonglong>(edges.size()));
            Agedge_t* e =
                agedge(g, nodes[i], nodes[static_cast<std::size_t>(t.destination)], c(key.constData()), 1);
            char* label = agstrdup_html(g, c(html.constData()));
            agxset(e, edgeLabel, label);
            agstrfree(g, label);
            edges.push_back(e);
            out.transitions.push_back(tr);
        }
    }
    if (gvLayout(graph.gvc, g, "dot") != 0) {
        throw std::runtime_error(
            "Graphviz could not lay out the state diagram (is its dot plug-in installed?)");
    }
    graph.laidOut = true;
    const boxf bb = GD_bb(g);
    const double h = bb.UR.y;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const QPointF centre = point(ND_coord(nodes[i]), h);
        QRectF& box = out.states[i].box;
        box.moveCenter(centre);
        out.bounds |= box;
    }
    for (std::size_t k = 0; k < edges.size(); ++k) {
        Transition& tr = out.transitions[k];
        const splines* spl = ED_spl(edges[k]);
        if (spl != nullptr && spl->size > 0) {
            const bezier& b = spl->list[0];
            QPainterPath p(point(b.list[0], h));
            for (int j = 1; j + 2 < b.size; j += 3) {
                p.cubicTo(point(b.list[j], h), point(b.list[j + 1], h), point(b.list[j + 2], h));
            }
            tr.path = p;
            tr.tipBase = point(b.list[b.size - 1], h);
            tr.tip = b.eflag ? point(b.ep, h) : tr.tipBase;
            if (!b.eflag && b.size >= 2) { // no room made for a head: take the spline's last direction
                tr.tipBase = point(b.list[b.size - 2], h);
            }
        }
        if (const textlabel_t* l = ED_label(edges[k]); l != nullptr) {
            tr.label.moveCenter(point(l->pos, h));
        }
        out.bounds |= tr.path.boundingRect() | tr.label;
    }
    return out;
}

} // namespace dtf::ui

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/PatchEdits.h"

#include "core/mission/MissionRules.h"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace dtf::core {

using sim::FloorPatch;
using sim::Vec2;

namespace {
FloorPatch polygonLike(const FloorPatch& p, std::vector<Vec2> vertices) {
    // A rectangle whose corners move one by one is a polygon from then on.
    return FloorPatch::polygon(p.name(), std::move(vertices), p.grey());
}

Vec2 rotated(Vec2 v, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

void requirePolygon(const FloorPatch& p) {
    if (p.kind() != FloorPatch::Kind::Polygon) {
        throw std::invalid_argument("floor patch '" + p.name() + "' has no vertices");
    }
}
} // namespace

FloorPatch movedPatch(const FloorPatch& p, Vec2 delta) {
    switch (p.kind()) {
    case FloorPatch::Kind::Disc:
        return FloorPatch::disc(p.name(), p.centre() + delta, p.radius(), p.grey());
    case FloorPatch::Kind::HalfPlane:
        return FloorPatch::halfPlane(p.name(), p.normal(), p.offset() + p.normal().dot(delta), p.grey());
    case FloorPatch::Kind::Polygon:
        if (p.isRectangle()) {
            return FloorPatch::rectangle(p.name(), p.centre() + delta, p.size(), p.angle(), p.grey());
        }
        {
            std::vector<Vec2> v = p.vertices();
            for (Vec2& q : v) {
                q = q + delta;
            }
            return polygonLike(p, std::move(v));
        }
    }
    return p;
}

FloorPatch withRadius(const FloorPatch& disc, double radius) {
    if (disc.kind() != FloorPatch::Kind::Disc) {
        throw std::invalid_argument("floor patch '" + disc.name() + "' is not a disc");
    }
    return FloorPatch::disc(disc.name(), disc.centre(), radius, disc.grey());
}

FloorPatch withCorner(const FloorPatch& r, std::size_t corner, Vec2 to) {
    if (!r.isRectangle() || corner > 3) {
        throw std::invalid_argument("floor patch '" + r.name() + "' has no corner " + std::to_string(corner));
    }
    const Vec2 opposite = r.vertices()[(corner + 2) % 4];
    const Vec2 across = rotated(to - opposite, -r.angle()); // in the rectangle's own frame
    return FloorPatch::rectangle(r.name(), (opposite + to) * 0.5, {std::abs(across.x), std::abs(across.y)},
                                 r.angle(), r.grey());
}

FloorPatch withAngle(const FloorPatch& r, double angle) {
    if (!r.isRectangle()) {
        throw std::invalid_argument("floor patch '" + r.name() + "' is not a rectangle");
    }
    return FloorPatch::rectangle(r.name(), r.centre(), r.size(), angle, r.grey());
}

FloorPatch withVertex(const FloorPatch& p, std::size_t i, Vec2 to) {
    requirePolygon(p);
    std::vector<Vec2> v = p.vertices();
    v.at(i) = to;
    return polygonLike(p, std::move(v));
}

FloorPatch withVertexAfter(const FloorPatch& p, std::size_t i, Vec2 at) {
    requirePolygon(p);
    std::vector<Vec2> v = p.vertices();
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(i + 1), at);
    return polygonLike(p, std::move(v));
}

FloorPatch withoutVertex(const FloorPatch& p, std::size_t i) {
    requirePolygon(p);
    std::vector<Vec2> v = p.vertices();
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
    return polygonLike(p, std::move(v));
}

PatchEdit farthestAllowed(const sim::Arena& arena, const FloorPatch& before,
                          const std::function<FloorPatch(double)>& edit) {
    std::string reason;
    // The edit at t, or nothing when it breaks a rule (the first reason kept for the message).
    const auto allowed = [&](double t) -> std::optional<FloorPatch> {
        try {
            FloorPatch p = edit(t);
            const auto breach = patchBreach(arena, p);
            if (!breach) {
                return p;
            }
            if (reason.empty()) {
                reason = breach->problem;
            }
        } catch (const std::invalid_argument& e) {
            if (reason.empty()) {
                reason = e.what();
            }
        }
        return std::nullopt;
    };
    if (auto whole = allowed(1.0)) {
        return {std::move(*whole), {}};
    }
    // Coarse steps first (the allowed edits need not be one interval: a polygon may cross itself and
    // uncross), then bisection between the last allowed step and the first refused one, so that a patch
    // dragged into a wall stops within a fraction of a millimetre of it.
    constexpr int kSteps = 64;
    for (int k = kSteps - 1; k > 0; --k) {
        std::optional<FloorPatch> p = allowed(static_cast<double>(k) / kSteps);
        if (!p) {
            continue;
        }
        double low = static_cast<double>(k) / kSteps, high = static_cast<double>(k + 1) / kSteps;
        for (int i = 0; i < 24; ++i) {
            const double mid = 0.5 * (low + high);
            if (std::optional<FloorPatch> q = allowed(mid)) {
                low = mid;
                p = std::move(q);
            } else {
                high = mid;
            }
        }
        return {std::move(*p), std::move(reason)};
    }
    return {before, std::move(reason)};
}

} // namespace dtf::core

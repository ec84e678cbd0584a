// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/arena/FloorPatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dtf::sim {

FloorPatch FloorPatch::disc(std::string name, Vec2 centre, double radius, double grey) {
    if (!(radius > 0.0)) {
        throw std::invalid_argument("floor patch '" + name + "': a disc needs a positive radius");
    }
    FloorPatch p;
    p.kind_ = Kind::Disc;
    p.name_ = std::move(name);
    p.centre_ = centre;
    p.radius_ = radius;
    p.grey_ = grey;
    return p;
}

FloorPatch FloorPatch::polygon(std::string name, std::vector<Vec2> vertices, double grey) {
    if (vertices.size() < 3) {
        throw std::invalid_argument("floor patch '" + name + "': a polygon needs at least 3 vertices");
    }
    FloorPatch p;
    p.kind_ = Kind::Polygon;
    p.name_ = std::move(name);
    p.vertices_ = std::move(vertices);
    p.grey_ = grey;
    // Convex (either orientation): keep the inward half-plane of every edge.
    const std::size_t n = p.vertices_.size();
    double area2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        area2 += p.vertices_[i].cross(p.vertices_[(i + 1) % n]);
    }
    const double orientation = area2 >= 0.0 ? 1.0 : -1.0;
    bool convex = true;
    for (std::size_t i = 0; i < n && convex; ++i) {
        const Vec2 a = p.vertices_[i], b = p.vertices_[(i + 1) % n], c = p.vertices_[(i + 2) % n];
        convex = orientation * (b - a).cross(c - b) > 0.0;
    }
    if (convex) {
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 a = p.vertices_[i], b = p.vertices_[(i + 1) % n];
            const Vec2 inward = Vec2{-(b - a).y, (b - a).x} * orientation;
            p.edgeHalfPlanes_.emplace_back(inward, inward.dot(a));
        }
    }
    return p;
}

FloorPatch FloorPatch::halfPlane(std::string name, Vec2 normal, double offset, double grey) {
    const double len = normal.length();
    if (!(len > 0.0)) {
        throw std::invalid_argument("floor patch '" + name + "': a half-plane needs a non-zero normal");
    }
    FloorPatch p;
    p.kind_ = Kind::HalfPlane;
    p.name_ = std::move(name);
    p.normal_ = normal / len;
    p.offset_ = offset / len;
    p.grey_ = grey;
    return p;
}

FloorPatch FloorPatch::rectangle(std::string name, Vec2 centre, Vec2 size, double angle, double grey) {
    if (!(size.x > 0.0) || !(size.y > 0.0)) {
        throw std::invalid_argument("floor patch '" + name +
                                    "': a rectangle needs a positive width and height");
    }
    const Vec2 u = Vec2{std::cos(angle), std::sin(angle)} * (0.5 * size.x);
    const Vec2 v = Vec2{-std::sin(angle), std::cos(angle)} * (0.5 * size.y);
    FloorPatch p =
        polygon(std::move(name), {centre - u - v, centre + u - v, centre + u + v, centre - u + v}, grey);
    p.rectangle_ = true;
    p.centre_ = centre;
    p.size_ = size;
    p.angle_ = angle;
    return p;
}

bool FloorPatch::contains(Vec2 q) const {
    switch (kind_) {
    case Kind::Disc:
        return (q - centre_).squaredLength() <= radius_ * radius_;
    case Kind::HalfPlane:
        return normal_.dot(q) >= offset_;
    case Kind::Polygon: {
        if (!edgeHalfPlanes_.empty()) {
            for (const auto& [n, c] : edgeHalfPlanes_) {
                if (n.dot(q) < c) {
                    return false;
                }
            }
            return true;
        }
        // Crossing number; points on an edge count as inside through the distance test below.
        bool inside = false;
        const std::size_t n = vertices_.size();
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const Vec2 a = vertices_[i];
            const Vec2 b = vertices_[j];
            if ((a.y > q.y) != (b.y > q.y)) {
                const double xCross = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
                if (q.x < xCross) {
                    inside = !inside;
                }
            }
        }
        if (inside) {
            return true;
        }
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            if (squaredDistanceToSegment(q, vertices_[j], vertices_[i]) <= 1e-24) {
                return true;
            }
        }
        return false;
    }
    }
    return false;
}

double FloorPatch::distance(Vec2 q) const {
    switch (kind_) {
    case Kind::Disc:
        return std::max(0.0, (q - centre_).length() - radius_);
    case Kind::HalfPlane:
        return std::max(0.0, offset_ - normal_.dot(q));
    case Kind::Polygon: {
        if (contains(q)) {
            return 0.0;
        }
        double best = std::numeric_limits<double>::infinity();
        const std::size_t n = vertices_.size();
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            best = std::min(best, squaredDistanceToSegment(q, vertices_[j], vertices_[i]));
        }
        return std::sqrt(best);
    }
    }
    return 0.0;
}

} // namespace dtf::sim

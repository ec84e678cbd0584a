// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/math/Vec2.h"

#include <string>
#include <vector>

namespace dtf::sim {

/// A region of the floor painted in one grey level: a disc, a polygon or a half-plane.
///
/// The same object answers "what colour is the floor here" for the ground sensors and "how far is
/// this robot from the patch" for the features, so there is one definition of the geometry. A rectangle
/// is a polygon of four vertices that remembers its centre, size and angle, so that an editor can resize
/// and turn it and a file can keep it a rectangle; to the simulation it is the polygon.
class FloorPatch {
public:
    enum class Kind { Disc, Polygon, HalfPlane };

    /// Grey levels as the ground sensor reads them (grayscale / 255).
    static constexpr double kBlack = 0.0;
    static constexpr double kGray = 0.5;
    static constexpr double kWhite = 1.0;

    static FloorPatch disc(std::string name, Vec2 centre, double radius, double grey);
    /// A simple polygon (convex or not) given by its vertices in order.
    static FloorPatch polygon(std::string name, std::vector<Vec2> vertices, double grey);
    /// The points p with normal.dot(p) >= offset; normal need not be unit length.
    static FloorPatch halfPlane(std::string name, Vec2 normal, double offset, double grey);
    /// A rectangle of `size` (width along the direction `angle`, radians counter-clockwise from +x, and
    /// height across it) around `centre`: the polygon of its corners, counter-clockwise from the one at
    /// -width/2, -height/2.
    static FloorPatch rectangle(std::string name, Vec2 centre, Vec2 size, double angle, double grey);

    Kind kind() const { return kind_; }
    const std::string& name() const { return name_; }
    double grey() const { return grey_; }

    /// The name and grey level change nothing of the geometry.
    void setName(std::string name) { name_ = std::move(name); }
    void setGrey(double grey) { grey_ = grey; }

    Vec2 centre() const { return centre_; }                         ///< Disc and rectangle only.
    double radius() const { return radius_; }                       ///< Disc only.
    const std::vector<Vec2>& vertices() const { return vertices_; } ///< Polygon (and rectangle) only.
    Vec2 normal() const { return normal_; }                         ///< Half-plane only (unit length).
    double offset() const { return offset_; }                       ///< Half-plane only.
    /// A polygon made by rectangle(): its width and height (metres) and angle (radians).
    bool isRectangle() const { return rectangle_; }
    Vec2 size() const { return size_; }
    double angle() const { return angle_; }

    /// True for a convex polygon (contains() is then a few dot products).
    bool isConvex() const { return !edgeHalfPlanes_.empty(); }

    bool contains(Vec2 p) const;
    /// Euclidean distance in metres from p to the patch, 0 inside it.
    double distance(Vec2 p) const;

    bool operator==(const FloorPatch&) const = default;

private:
    FloorPatch() = default;

    Kind kind_ = Kind::Disc;
    std::string name_;
    double grey_ = kGray;
    Vec2 centre_;
    double radius_ = 0.0;
    std::vector<Vec2> vertices_;
    // For convex polygons: one inward half-plane per edge (normal, offset), so contains() is a few dot
    // products.
    std::vector<std::pair<Vec2, double>> edgeHalfPlanes_;
    Vec2 normal_;
    double offset_ = 0.0;
    bool rectangle_ = false;
    Vec2 size_;
    double angle_ = 0.0;
};

} // namespace dtf::sim

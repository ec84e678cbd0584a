// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/ProximitySensor.h"

#include <algorithm>
#include <cmath>

namespace dtf::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Directions {
    std::array<double, ProximitySensor::kCount> angle; // as RM3 reports them
    std::array<Vec2, ProximitySensor::kCount> unit;
    std::array<Vec2, ProximitySensor::kCount> cast; // where the rays go
};

const Directions& sensorDirections() {
    static const Directions d = [] {
        Directions r{};
        // The control interface reports sensor i at pi / k_i for these k (17, 50, 90, 150, 210, 270, 310
        // and 343 degrees), while the simulated ring casts ray i at 11.25 + 45 i degrees: both as in
        // argos3-epuck, whose controllers (and so every AutoMoDe module) see exactly this pairing.
        constexpr double divisors[ProximitySensor::kCount] = {10.5884, 3.5999, 2.0,    1.2,
                                                              0.8571,  0.6667, 0.5806, 0.5247};
        for (int i = 0; i < ProximitySensor::kCount; ++i) {
            r.angle[i] = normalizeAngle(kPi / divisors[i]);
            r.unit[i] = Vec2::polar(1.0, r.angle[i]);
            r.cast[i] = Vec2::polar(1.0, normalizeAngle(kPi / 16.0 + i * kPi / 4.0));
        }
        return r;
    }();
    return d;
}
} // namespace

const std::array<double, ProximitySensor::kCount>& ProximitySensor::angles() {
    return sensorDirections().angle;
}

const std::array<Vec2, ProximitySensor::kCount>& ProximitySensor::directions() {
    return sensorDirections().unit;
}

const std::array<Vec2, ProximitySensor::kCount>& ProximitySensor::rayDirections() {
    return sensorDirections().cast;
}

double ProximitySensor::valueAtDistance(double x) {
    return clamp01(298.701 * x * x - 36.8961 * x + 1.08212);
}

void ProximitySensor::read(const RobotBody& self, std::span<const Neighbour> near, const Arena& arena,
                           base::RandomGenerator& rng, Readings& out) const {
    constexpr double reach = kRingRadius + kRayLength;
    const std::vector<Wall>& walls = arena.walls();
    // Most of the time nothing is within 8.6 cm: find out cheaply before casting any ray.
    bool wallNear = false;
    for (const Wall& w : walls) {
        wallNear |= w.signedDistance(self.position) <= reach;
    }
    bool robotNear = false;
    for (const Neighbour& n : near) {
        robotNear |= n.distance <= kRobotReach;
    }
    if (!wallNear && !robotNear) {
        out.fill(0.0);
    } else {
        castRays(self, near, walls, out);
    }
    if (noise_ > 0.0) {
        for (int i = 0; i < kCount; i += 2) {
            double a, b;
            rng.uniformPair(a, b);
            out[i] = clamp01(out[i] + noise_ * (2.0 * a - 1.0));
            out[i + 1] = clamp01(out[i + 1] + noise_ * (2.0 * b - 1.0));
        }
    }
}

void ProximitySensor::castRays(const RobotBody& self, std::span<const Neighbour> near,
                               const std::vector<Wall>& walls, Readings& out) {
    const Directions& dirs = sensorDirections();
    std::array<double, kCount> hit;
    hit.fill(kRayLength + 1.0);    // "no hit"
    std::array<Vec2, kCount> rays; // world directions
    for (int i = 0; i < kCount; ++i) {
        rays[i] = dirs.cast[i].rotated(self.cosHeading, self.sinHeading);
    }
    // Walls: the arena is convex, so from inside the first crossing of any wall line is the boundary.
    for (const Wall& w : walls) {
        const double centreDistance = w.signedDistance(self.position);
        if (centreDistance > kRingRadius + kRayLength) {
            continue;
        }
        for (int i = 0; i < kCount; ++i) {
            const double facing = rays[i].dot(w.inwardNormal);
            const double originDistance = centreDistance + kRingRadius * facing;
            // A ray that starts beyond the wall's face (a robot pressed into the wall) enters no wall: as
            // in the reference's ray queries, a shape is hit only where the ray enters it.
            if (originDistance > 0.0 && facing < 0.0) { // the ray heads for the wall
                hit[i] = std::min(hit[i], originDistance / -facing);
            }
        }
    }
    // Robots: ray against disc, origin-relative coordinates.
    constexpr double r2 = epuck::kBodyRadius * epuck::kBodyRadius;
    for (const Neighbour& n : near) {
        if (n.distance > kRobotReach) {
            continue;
        }
        for (int i = 0; i < kCount; ++i) {
            const Vec2 u = rays[i];
            const Vec2 f = u * kRingRadius - n.offset; // ray origin minus disc centre
            const double c = f.squaredLength() - r2;
            const double b = f.dot(u);
            // Nor does a ray that starts inside another robot (bodies overlapping by over a millimetre)
            // see that robot.
            if (c <= 0.0) {
                continue;
            }
            const double disc = b * b - c;
            if (b >= 0.0 || disc < 0.0) {
                continue;
            }
            hit[i] = std::min(hit[i], -b - std::sqrt(disc));
        }
    }
    for (int i = 0; i < kCount; ++i) {
        out[i] = hit[i] <= kRayLength ? valueAtDistance(hit[i]) : 0.0;
    }
}

} // namespace dtf::sim

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cfloat>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dtf::sim {

/// A 2-D vector in metres (or unitless), counter-clockwise angles in radians.
struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    constexpr Vec2() = default;
    constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

    /// The vector of the given length pointing at the given angle (ARGoS's CVector2(length, angle)).
    static Vec2 polar(double length, double angle) {
        return {length * std::cos(angle), length * std::sin(angle)};
    }

    constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
    constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
    constexpr Vec2 operator-() const { return {-x, -y}; }
    constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
    constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
    constexpr Vec2& operator+=(Vec2 o) {
        x += o.x;
        y += o.y;
        return *this;
    }
    constexpr Vec2& operator-=(Vec2 o) {
        x -= o.x;
        y -= o.y;
        return *this;
    }
    constexpr bool operator==(const Vec2&) const = default;

    constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
    /// z component of the 3-D cross product: positive when o is counter-clockwise of this.
    constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
    constexpr double squaredLength() const { return x * x + y * y; }
    double length() const { return std::sqrt(squaredLength()); }
    double angle() const { return std::atan2(y, x); }
    /// Rotates by the angle whose cosine and sine are given (avoids recomputing them per point).
    constexpr Vec2 rotated(double c, double s) const { return {c * x - s * y, s * x + c * y}; }
    Vec2 rotated(double angle) const { return rotated(std::cos(angle), std::sin(angle)); }
};

constexpr Vec2 operator*(double s, Vec2 v) {
    return v * s;
}

/// Clamps to [0, 1] without branches: noise makes clamping branches unpredictable, and GCC keeps the
/// branch for the ?: and std::min/max spellings. (NaN never reaches here.)
inline double clamp01(double v) {
#if defined(__SSE2__)
    const __m128d x = _mm_set_sd(v);
    return _mm_cvtsd_f64(_mm_min_sd(_mm_max_sd(x, _mm_setzero_pd()), _mm_set_sd(1.0)));
#else
    return std::fmin(std::fmax(v, 0.0), 1.0);
#endif
}

/// Maps an angle to [-pi, pi]: exactly std::remainder(a, 2 pi), only faster (with hardware FMA).
inline double normalizeAngle(double a) {
    static_assert(FLT_EVAL_METHOD == 0, "the rounding below needs doubles evaluated as doubles");
    constexpr double pi = 3.14159265358979323846;
    constexpr double twoPi = 2.0 * pi;
    // Most angles are already in range; remainder() would return them unchanged.
    if (a >= -pi && a <= pi) {
        return a;
    }
    // glibc's remainder() switches the rounding mode twice (a third of the cost of sensing a robot's
    // heading). The remainder is a - n 2pi for the integer n nearest to a / 2pi, and it is exactly
    // representable, so one fused multiply-add gives it without error. The quotient's rounding may pick
    // the wrong n only when a is within an ulp of a half-turn boundary; the result then has |r| >= pi,
    // and remainder() itself decides. (The magic constant rounds to the nearest integer, ties to even,
    // for |q| < 2^51; angles here are a few thousand radians at most.)
    const double q = a / twoPi;
    if (q > -0x1p51 && q < 0x1p51) {
        const double n = (q + 0x1.8p52) - 0x1.8p52;
        const double r = std::fma(-n, twoPi, a);
        if (r > -pi && r < pi) {
            return r != 0.0 ? r : std::copysign(0.0, a); // a zero remainder has the sign of a
        }
    }
    return std::remainder(a, twoPi);
}

/// Squared distance from p to the segment [a, b].
inline double squaredDistanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = ab.squaredLength();
    double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return (p - (a + ab * t)).squaredLength();
}

} // namespace dtf::sim

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace dtf::sim {

/// The one colour table used for emitting and perceiving (AutoMoDe's codes; docs/model.md, "The e-puck").
///
/// The public AutoMoDe tip commit emits tuned RGB values for real LEDs that no longer match what the
/// simulated camera perceives; we use the simulation table for both (docs/model.md, "The e-puck").
enum class Colour : std::uint8_t { Off = 0, Green = 1, Blue = 2, Red = 3, Yellow = 4, Magenta = 5, Cyan = 6 };

inline constexpr int kColourCount = 7;

struct Rgb {
    std::uint8_t r, g, b;
};

constexpr Rgb rgb(Colour c) {
    switch (c) {
    case Colour::Green:
        return {0, 255, 0};
    case Colour::Blue:
        return {0, 0, 255};
    case Colour::Red:
        return {255, 0, 0};
    case Colour::Yellow:
        return {255, 255, 0};
    case Colour::Magenta:
        return {255, 0, 255};
    case Colour::Cyan:
        return {0, 255, 255};
    case Colour::Off:
        break;
    }
    return {0, 0, 0};
}

constexpr std::string_view colourName(Colour c) {
    constexpr std::string_view names[kColourCount] = {"off",    "green",   "blue", "red",
                                                      "yellow", "magenta", "cyan"};
    return names[static_cast<int>(c)];
}

/// The colour with the given AutoMoDe code, or nothing for a code outside 0..6.
constexpr std::optional<Colour> colourFromCode(int code) {
    if (code < 0 || code >= kColourCount) {
        return std::nullopt;
    }
    return static_cast<Colour>(code);
}

/// The colour with the given lower-case name ("red", "off", ...), or nothing.
constexpr std::optional<Colour> colourFromName(std::string_view name) {
    for (int i = 0; i < kColourCount; ++i) {
        if (colourName(static_cast<Colour>(i)) == name) {
            return static_cast<Colour>(i);
        }
    }
    return std::nullopt;
}

} // namespace dtf::sim

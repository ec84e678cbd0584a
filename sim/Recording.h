// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/AtomicFile.h"
#include "sim/Simulation.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dtf::sim {

/// A run, step by step, for replays: every robot's pose, LED colour and controller state, and the colour
/// of every wall block.
///
/// File format "DTF recording" 1.0, little-endian:
///   header: 8 bytes "DTFREC\r\n", u16 major = 1, u16 minor = 0, u32 header size in bytes (40),
///           u32 robots, u32 blocks, f64 control step (s), u64 seed;
///   then one frame per observation (the start, then after each step):
///           i32 step, blocks x u8 colour code, robots x (f32 x, f32 y, f32 heading, u8 led, u8 state).
/// Readers refuse another major version; a newer minor version may only append fields at the end of
/// the header, which readers skip using the header size.
struct Recording {
    static constexpr std::uint16_t kMajorVersion = 1;
    static constexpr std::uint16_t kMinorVersion = 0;

    struct RobotFrame {
        float x = 0, y = 0, heading = 0;
        Colour led = Colour::Off;
        std::uint8_t state = 0;
    };
    struct Frame {
        int step = 0;
        std::vector<Colour> blocks;
        std::vector<RobotFrame> robots;
    };

    int robotCount = 0;
    int blockCount = 0;
    double controlStep = Simulation::kControlStep;
    std::uint64_t seed = 0;
    std::vector<Frame> frames;

    /// Reads a recording; throws std::runtime_error naming the file and the problem.
    static Recording load(const std::string& path);
};

/// Records a simulation as it runs into a file, written atomically: attach it as the observer, call
/// finish() after the run. Without finish() nothing appears at the path.
class RecordingWriter final : public SimulationObserver {
public:
    /// Throws std::runtime_error when the file cannot be written (before anything is simulated).
    explicit RecordingWriter(const std::string& path);
    void observe(const Simulation& simulation) override;
    void finish();

private:
    base::AtomicFile file_;
    bool headerWritten_ = false;
    std::string buffer_;
};

/// Records a simulation into memory, for a replay that is shown rather than saved: attach it as the
/// observer; recording() holds every frame so far.
class RecordingCollector final : public SimulationObserver {
public:
    void observe(const Simulation& simulation) override;
    const Recording& recording() const { return recording_; }
    Recording take() { return std::move(recording_); }

private:
    Recording recording_;
};

} // namespace dtf::sim

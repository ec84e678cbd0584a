// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/Recording.h"

#include "base/ReadFile.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace dtf::sim {

static_assert(std::endian::native == std::endian::little, "recordings are written little-endian");

namespace {
constexpr char kMagic[8] = {'D', 'T', 'F', 'R', 'E', 'C', '\r', '\n'};
constexpr std::size_t kHeaderSize = 8 + 2 + 2 + 4 + 4 + 4 + 8 + 8;
constexpr std::size_t kRobotFrameSize = 4 * 3 + 1 + 1;

template <typename T>
void put(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

template <typename T>
T get(const std::string& in, std::size_t& at) {
    T value;
    std::memcpy(&value, in.data() + at, sizeof(T));
    at += sizeof(T);
    return value;
}
} // namespace

RecordingWriter::RecordingWriter(const std::string& path) : file_(path) {
}

void RecordingWriter::observe(const Simulation& sim) {
    if (!headerWritten_) {
        buffer_.append(kMagic, sizeof kMagic);
        put<std::uint16_t>(buffer_, Recording::kMajorVersion);
        put<std::uint16_t>(buffer_, Recording::kMinorVersion);
        put<std::uint32_t>(buffer_, static_cast<std::uint32_t>(kHeaderSize));
        put<std::uint32_t>(buffer_, static_cast<std::uint32_t>(sim.robotCount()));
        put<std::uint32_t>(buffer_, static_cast<std::uint32_t>(sim.blockColours().size()));
        put<double>(buffer_, Simulation::kControlStep);
        put<std::uint64_t>(buffer_, sim.settings().seed);
        headerWritten_ = true;
    }
    put<std::int32_t>(buffer_, sim.stepsDone());
    for (Colour c : sim.blockColours()) {
        put<std::uint8_t>(buffer_, static_cast<std::uint8_t>(c));
    }
    for (int i = 0; i < sim.robotCount(); ++i) {
        const RobotBody& b = sim.robot(i);
        put<float>(buffer_, static_cast<float>(b.position.x));
        put<float>(buffer_, static_cast<float>(b.position.y));
        put<float>(buffer_, static_cast<float>(b.heading));
        put<std::uint8_t>(buffer_, static_cast<std::uint8_t>(b.led));
        put<std::uint8_t>(buffer_, static_cast<std::uint8_t>(sim.controller(i).stateIndex()));
    }
    if (buffer_.size() > (1u << 20)) {
        file_.write(buffer_);
        buffer_.clear();
    }
}

void RecordingWriter::finish() {
    file_.write(buffer_);
    buffer_.clear();
    file_.commit();
}

Recording Recording::load(const std::string& path) {
    const std::optional<std::string> file = base::readFile(path);
    if (!file) {
        throw std::runtime_error(path + ": cannot open the recording");
    }
    const std::string& data = *file;
    if (data.size() < kHeaderSize || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) {
        throw std::runtime_error(path + ": not a DTF recording");
    }
    std::size_t at = sizeof kMagic;
    const auto major = get<std::uint16_t>(data, at);
    get<std::uint16_t>(data, at); // minor: nothing to do for 1.x
    if (major != kMajorVersion) {
        throw std::runtime_error(path + ": recording format version " + std::to_string(major) +
                                 ".x is not supported (this program reads 1.x)");
    }
    const auto headerSize = get<std::uint32_t>(data, at);
    if (headerSize < kHeaderSize || headerSize > data.size()) {
        throw std::runtime_error(path + ": corrupt recording header");
    }
    Recording r;
    r.robotCount = static_cast<int>(get<std::uint32_t>(data, at));
    r.blockCount = static_cast<int>(get<std::uint32_t>(data, at));
    r.controlStep = get<double>(data, at);
    r.seed = get<std::uint64_t>(data, at);
    at = headerSize; // fields a newer minor version appended
    const std::size_t frameSize =
        4 + static_cast<std::size_t>(r.blockCount) + static_cast<std::size_t>(r.robotCount) * kRobotFrameSize;
    if (r.robotCount > 100000 || r.blockCount > 100000 || (data.size() - at) % frameSize != 0) {
        throw std::runtime_error(path + ": truncated or corrupt recording");
    }
    const std::size_t frames = (data.size() - at) / frameSize;
    r.frames.resize(frames);
    for (Frame& f : r.frames) {
        f.step = get<std::int32_t>(data, at);
        f.blocks.resize(static_cast<std::size_t>(r.blockCount));
        for (Colour& c : f.blocks) {
            const auto code = get<std::uint8_t>(data, at);
            c = colourFromCode(code).value_or(Colour::Off);
        }
        f.robots.resize(static_cast<std::size_t>(r.robotCount));
        for (RobotFrame& rf : f.robots) {
            rf.x = get<float>(data, at);
            rf.y = get<float>(data, at);
            rf.heading = get<float>(data, at);
            rf.led = colourFromCode(get<std::uint8_t>(data, at)).value_or(Colour::Off);
            rf.state = get<std::uint8_t>(data, at);
        }
    }
    return r;
}

void RecordingCollector::observe(const Simulation& sim) {
    if (recording_.frames.empty()) {
        recording_.robotCount = sim.robotCount();
        recording_.blockCount = static_cast<int>(sim.blockColours().size());
        recording_.seed = sim.settings().seed;
    }
    Recording::Frame f;
    f.step = sim.stepsDone();
    f.blocks.assign(sim.blockColours().begin(), sim.blockColours().end());
    f.robots.reserve(static_cast<std::size_t>(sim.robotCount()));
    for (int i = 0; i < sim.robotCount(); ++i) {
        const RobotBody& b = sim.robot(i);
        f.robots.push_back({static_cast<float>(b.position.x), static_cast<float>(b.position.y),
                            static_cast<float>(b.heading), b.led,
                            static_cast<std::uint8_t>(sim.controller(i).stateIndex())});
    }
    recording_.frames.push_back(std::move(f));
}

} // namespace dtf::sim

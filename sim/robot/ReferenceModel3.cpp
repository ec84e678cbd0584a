// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/ReferenceModel3.h"

#include <algorithm>

namespace dtf::sim {

ReferenceModel3::ReferenceModel3() {
    packets_.reserve(64);
    blobs_.reserve(64);
    messages_.reserve(256);
}

void ReferenceModel3::reset() {
    proximity_ = {};
    groundValue_ = 0.5;
    neighbourCount_ = 0;
    colourCount_.fill(0);
    colourVector_.fill({});
    proximityReadings_.fill(0.0);
    groundReadings_.fill(0.0);
    groundHistoryCount_ = 0;
    groundHistoryNext_ = 0;
    packets_.clear();
    blobs_.clear();
    messages_.clear();
}

void ReferenceModel3::update(int step, const ProximitySensor::Readings& proximity,
                             const GroundSensor::Readings& ground, std::span<const RabPacket> packets,
                             std::span<const CameraBlob> blobs) {
    // Proximity vector.
    proximityReadings_ = proximity;
    const auto& units = ProximitySensor::directions();
    Vec2 sum;
    for (int i = 0; i < ProximitySensor::kCount; ++i) {
        sum += units[i] * proximity[i];
    }
    const double len = sum.length();
    proximity_ = len > 1.0 ? sum / len : sum;

    // Ground: majority over the last 5 steps of 3 sensors (more than 10 of 15 black or white).
    groundReadings_ = ground;
    for (double g : ground) {
        groundHistory_[groundHistoryNext_] = g;
        groundHistoryNext_ = (groundHistoryNext_ + 1) % static_cast<int>(groundHistory_.size());
        groundHistoryCount_ = std::min(groundHistoryCount_ + 1, static_cast<int>(groundHistory_.size()));
    }
    int black = 0;
    int white = 0;
    for (int i = 0; i < groundHistoryCount_; ++i) {
        black += groundHistory_[i] < 0.03;
        white += groundHistory_[i] > 0.85;
    }
    groundValue_ = black > 10 ? 0.0 : (white > 10 ? 1.0 : 0.5);

    // Range-and-bearing: the simulated board delivers at most one packet per sender and step, so the
    // number of packets is the number of distinct neighbours heard.
    packets_.assign(packets.begin(), packets.end());
    neighbourCount_ = static_cast<int>(packets_.size());
    std::erase_if(messages_, [step](const BufferedMessage& m) { return step - m.step >= kMessageLifetimeSteps; });
    for (const RabPacket& p : packets_) {
        messages_.push_back({step, p});
    }

    // Camera, summed per colour.
    blobs_.assign(blobs.begin(), blobs.end());
    colourCount_.fill(0);
    colourVector_.fill({});
    for (const CameraBlob& b : blobs_) {
        const int c = static_cast<int>(b.colour);
        ++colourCount_[c];
        colourVector_[c] += b.direction * (1.0 / (b.distanceCm + 1.0));
    }
}

Vec2 ReferenceModel3::neighbourAttraction() const {
    Vec2 sum;
    for (const BufferedMessage& m : messages_) {
        sum += Vec2::polar(1.0 / (1.0 + m.packet.rangeCm), m.packet.bearing);
    }
    return sum;
}

} // namespace dtf::sim

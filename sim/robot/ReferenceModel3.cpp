// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/ReferenceModel3.h"

#include <algorithm>

namespace dtf::sim {

ReferenceModel3::ReferenceModel3() {
    // Enough for the experiments' swarms; more grows on demand (this is memory per robot).
    packets_.reserve(16);
    blobs_.reserve(16);
    messages_.reserve(64);
}

void ReferenceModel3::reset() {
    proximity_ = {};
    groundValue_ = 0.5;
    neighbourCount_ = 0;
    camera_ = {};
    proximityReadings_.fill(0.0);
    groundReadings_.fill(0.0);
    groundHistoryCount_ = 0;
    groundHistoryNext_ = 0;
    groundBlack_ = 0;
    groundWhite_ = 0;
    packets_.clear();
    blobs_.clear();
    messages_.clear();
}

void ReferenceModel3::update(int step, const ProximitySensor::Readings& proximity,
                             const GroundSensor::Readings& ground, std::vector<RabPacket>& packets,
                             const CameraSummary& camera, std::vector<CameraBlob>& blobs) {
    proximityReadings_ = proximity;
    groundReadings_ = ground;
    packets_.swap(packets);
    camera_ = camera;
    blobs_.swap(blobs);
    process(step);
}

void ReferenceModel3::process(int step) {
    // Proximity vector.
    const auto& units = ProximitySensor::directions();
    Vec2 sum;
    for (int i = 0; i < ProximitySensor::kCount; ++i) {
        sum += units[i] * proximityReadings_[i];
    }
    // Clipped to length 1. (sum^2 > 1 and sqrt(sum^2) > 1 differ only when the root rounds to 1, where
    // dividing by it changes nothing; the root is rarely needed.)
    proximity_ = sum.squaredLength() > 1.0 ? sum / sum.length() : sum;

    // Ground: majority over the last 5 steps of 3 sensors (more than 10 of 15 black or white).
    constexpr int capacity = static_cast<int>(std::tuple_size_v<decltype(groundHistory_)>);
    for (double g : groundReadings_) {
        if (groundHistoryCount_ == capacity) { // forget the oldest reading
            const double old = groundHistory_[groundHistoryNext_];
            groundBlack_ -= old < 0.03;
            groundWhite_ -= old > 0.85;
        } else {
            ++groundHistoryCount_;
        }
        groundHistory_[groundHistoryNext_] = g;
        groundBlack_ += g < 0.03;
        groundWhite_ += g > 0.85;
        groundHistoryNext_ = groundHistoryNext_ + 1 == capacity ? 0 : groundHistoryNext_ + 1;
    }
    groundValue_ = groundBlack_ > 10 ? 0.0 : (groundWhite_ > 10 ? 1.0 : 0.5);

    // Range-and-bearing: the simulated board delivers at most one packet per sender and step, so the
    // number of packets is the number of distinct neighbours heard.
    neighbourCount_ = static_cast<int>(packets_.size());
    // Messages are kept in arrival order, so the expired ones are a prefix.
    const auto firstAlive =
        std::find_if(messages_.begin(), messages_.end(),
                     [step](const BufferedMessage& m) { return step - m.step < kMessageLifetimeSteps; });
    messages_.erase(messages_.begin(), firstAlive);
    for (const RabPacket& p : packets_) {
        messages_.push_back({step, p});
    }
}

Vec2 ReferenceModel3::neighbourAttraction() const {
    Vec2 sum;
    for (const BufferedMessage& m : messages_) {
        sum += m.packet.direction * (1.0 / (1.0 + m.packet.rangeCm));
    }
    return sum;
}

} // namespace dtf::sim

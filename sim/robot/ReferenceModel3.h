// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/robot/GroundSensor.h"
#include "sim/robot/OmnidirectionalCamera.h"
#include "sim/robot/ProximitySensor.h"
#include "sim/robot/RangeAndBearing.h"

#include <array>
#include <span>
#include <vector>

namespace dtf::sim {

/// What reference model RM3 makes of the raw sensor readings, per robot (docs/model.md, "Reference model
/// RM3"): the proximity vector, the 5-step ground majority, the neighbour count of this step, a 10-step
/// buffer of range-and-bearing messages, and the camera's blobs summed per colour.
///
/// This is everything a controller may read; controllers never see the world.
class ReferenceModel3 {
public:
    static constexpr int kGroundHistorySteps = 5;
    static constexpr int kMessageLifetimeSteps = 10;

    struct Light {
        double value = 0.0; ///< 1 when any light sensor exceeds 0.2 (no light in these arenas).
        double angle = 0.0;
    };

    ReferenceModel3();

    /// Forgets all history (a new run).
    void reset();

    /// Takes in this step's readings. `step` counts control steps from 0. The packet and blob lists are
    /// swapped in (no copy): the caller gets last step's lists back, to clear and refill. The blob list
    /// may be empty: the modules use only the summary.
    void update(int step, const ProximitySensor::Readings& proximity, const GroundSensor::Readings& ground,
                std::vector<RabPacket>& packets, const CameraSummary& camera, std::vector<CameraBlob>& blobs);

    // The simulation's path, without copies: the sensors write this step's readings straight into the
    // inputs (packets and blobs cleared first), then process() makes RM3's values of them.
    ProximitySensor::Readings& proximityInput() { return proximityReadings_; }
    GroundSensor::Readings& groundInput() { return groundReadings_; }
    std::vector<RabPacket>& packetInput() { return packets_; }
    CameraSummary& cameraInput() { return camera_; }
    std::vector<CameraBlob>& blobInput() { return blobs_; }
    void process(int step);

    // --- RM3 values, as the modules use them -------------------------------------------------------
    /// Sum of the eight (reading, angle) vectors, length clipped to 1; robot frame.
    Vec2 proximityVector() const { return proximity_; }
    /// 0 (black), 0.5 (gray) or 1 (white).
    double groundValue() const { return groundValue_; }
    /// Distinct robots heard this step.
    int neighbourCount() const { return neighbourCount_; }
    /// Sum over the buffered messages of (1 / (1 + range_cm), bearing): the reference's attraction
    /// vector to neighbours for a unit gain; multiply by alpha for Attraction/Repulsion.
    Vec2 neighbourAttraction() const;
    Light light() const { return {}; }
    /// Camera blobs of colour c at 6 cm or more (all blobs the camera reports are). Zero on a step for which
    /// the controller said it would not read the camera (RobotController::readsCameraNextStep()).
    int colourBlobCount(Colour c) const { return camera_.count[static_cast<std::size_t>(c)]; }
    /// Sum over those blobs of (1 / (d_cm + 1), blob angle), robot frame.
    Vec2 colourVector(Colour c) const { return camera_.vector[static_cast<std::size_t>(c)]; }

    // --- raw readings of this step, for tests, recordings and views -------------------------------
    const ProximitySensor::Readings& proximityReadings() const { return proximityReadings_; }
    const GroundSensor::Readings& groundReadings() const { return groundReadings_; }
    std::span<const RabPacket> packets() const { return packets_; }
    /// Every camera blob; empty unless SimulationSettings::keepCameraBlobs (the modules need only the sums).
    std::span<const CameraBlob> blobs() const { return blobs_; }

private:
    struct BufferedMessage {
        int step;
        RabPacket packet;
    };

    Vec2 proximity_;
    double groundValue_ = 0.5;
    int neighbourCount_ = 0;
    CameraSummary camera_;

    ProximitySensor::Readings proximityReadings_{};
    GroundSensor::Readings groundReadings_{};
    std::array<double, kGroundHistorySteps * GroundSensor::kCount> groundHistory_{};
    int groundHistoryCount_ = 0;
    int groundHistoryNext_ = 0;
    int groundBlack_ = 0; // readings < 0.03 in the history
    int groundWhite_ = 0; // readings > 0.85 in the history
    std::vector<RabPacket> packets_;
    std::vector<CameraBlob> blobs_;
    std::vector<BufferedMessage> messages_;
};

} // namespace dtf::sim

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/RobotController.h"
#include "sim/control/StateMachine.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>

namespace dtf::core {

/// A controller file that cannot be read; what() names the file, the field and the problem.
class ControllerFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The control software of a design, as a file (JSON, versioned) that holds AutoMoDe FSM strings:
///
///     {"format": "dtf-controller", "version": 1, "kind": "state-machine",
///      "modules": "tuttifrutti", "fsm": "--nstates 1 --s0 1 --cle0 4"}
///     {"format": "dtf-controller", "version": 1, "kind": "switched", "modules": "chocolate",
///      "first": "--nstates ...", "second": "--nstates ...", "switch": "blue-block"}
///
/// A state machine runs on every robot; a switched controller runs `first` until the robot's camera
/// sees a blue block, then `second` for good (DTF-2SO, the manual baseline).
struct ControllerDescription {
    static constexpr int kVersion = 1;

    sim::StateMachine first;
    std::optional<sim::StateMachine> second; ///< set for a switched controller
    std::string modules = "tuttifrutti";     ///< the module set the machines come from (informational)
    std::string note;                        ///< free text (how it was made)

    bool switched() const { return second.has_value(); }
    sim::ControllerFactory factory() const;

    nlohmann::json json() const;
    /// `source` names the file in error messages.
    static ControllerDescription fromJson(const nlohmann::json& j, const std::string& source);
    static ControllerDescription load(const std::string& path);
    /// Written atomically: an existing file is replaced only by a complete new one.
    void save(const std::string& path) const;
};

} // namespace dtf::core

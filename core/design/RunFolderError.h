// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>

namespace dtf::core {

/// A run folder that cannot be used: it holds another run, or no run, or one of its files is broken or
/// cannot be written; what() names the folder or file, the field and the problem.
class RunFolderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace dtf::core

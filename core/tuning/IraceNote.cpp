// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/IraceNote.h"

#include <iomanip>
#include <sstream>

namespace dtf::core {

std::string iraceNote(const std::string& text, std::time_t when) {
    std::tm utc{};
    gmtime_r(&when, &utc); // not std::gmtime: notes come from several threads (target runner retries)
    std::ostringstream out;
    out << "# " << std::put_time(&utc, "%Y-%m-%d %H:%M:%S") << " UTC: " << text;
    return out.str();
}

std::string iraceNote(const std::string& text) {
    return iraceNote(text, std::time(nullptr));
}

} // namespace dtf::core

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignTiming.h"

#include "base/JsonFile.h"
#include "core/design/RunFolderError.h"

#include <limits>

namespace dtf::core {

namespace {
constexpr const char* kFormat = "dtf-design-timing";
}

nlohmann::json DesignTiming::json() const {
    return {{"format", kFormat},
            {"version", kVersion},
            {"seconds", seconds},
            {"cpuSeconds", cpuSeconds},
            {"experimentsRun", experimentsRun},
            {"sittings", sittings},
            {"threads", threads},
            {"slotSeconds", slotSeconds},
            {"busySlotSeconds", busySlotSeconds}};
}

DesignTiming DesignTiming::fromJson(const nlohmann::json& j, const std::string& source) {
    try {
        const base::JsonField root(j, source);
        constexpr long long kMost = std::numeric_limits<long long>::max();
        DesignTiming t;
        if (!root.has("format")) { // one sitting, as written before timing had a format
            t.seconds = root["seconds"].number();
            t.cpuSeconds = root["cpuSecondsHere"].number();
            t.experimentsRun = root["experimentsRunHere"].integer(0, kMost);
            t.threads = root["threads"].integerIn(0, 1 << 20);
            t.sittings = 1;
            return t;
        }
        const base::FormatVersion v = base::checkFormatVersion(root, kFormat, kVersion);
        t.seconds = root["seconds"].number();
        t.cpuSeconds = root["cpuSeconds"].number();
        t.experimentsRun = root["experimentsRun"].integer(0, kMost);
        t.sittings = root["sittings"].integerIn(0, 1 << 20);
        t.threads = root["threads"].integerIn(0, 1 << 20);
        if (v.major >= 2) {
            t.slotSeconds = root["slotSeconds"].number();
            t.busySlotSeconds = root["busySlotSeconds"].number();
        }
        return t;
    } catch (const base::JsonFileError& e) {
        throw RunFolderError(e.what());
    }
}

} // namespace dtf::core

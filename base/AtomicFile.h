// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace dtf::base {

/// Writes a file so that readers only ever see the old content or the complete new content: the bytes go
/// to a temporary file in the same folder, which commit() flushes to disk and renames over the target.
/// Destroyed without commit() (an error, an exception), it removes the temporary file and leaves the
/// target as it was.
class AtomicFile {
public:
    /// Opens the temporary file; throws std::runtime_error naming the path and the reason when the folder
    /// cannot be written.
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const void* data, std::size_t size);
    void write(std::string_view text) { write(text.data(), text.size()); }
    /// Makes the new content visible under the target path; throws std::runtime_error on failure.
    /// Renames the complete file over the target. With `durable` (the default) it first syncs it to
    /// disk, so that it survives a power cut too; without, it is atomic against a killed process only
    /// (for files rewritten many times a second, such as a tuner's checkpoint).
    void commit(bool durable = true);

    const std::string& path() const { return path_; }

    /// Writes the whole content atomically in one call.
    static void writeAll(const std::string& path, std::string_view content, bool durable = true);

private:
    std::string path_;
    std::string tempPath_;
    std::FILE* file_ = nullptr;
    bool failed_ = false;
};

} // namespace dtf::base

// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/AtomicFile.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace dtf::base {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    if (path_.empty()) {
        throw std::runtime_error("cannot write a file with an empty name");
    }
    std::string pattern = path_ + ".tmp-XXXXXX";
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) {
        throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno));
    }
    ::fchmod(fd, 0644);
    tempPath_ = pattern;
    file_ = ::fdopen(fd, "wb");
    if (file_ == nullptr) {
        const int err = errno;
        ::close(fd);
        ::unlink(tempPath_.c_str());
        throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(err));
    }
}

AtomicFile::~AtomicFile() {
    if (file_ != nullptr) {
        std::fclose(file_);
        ::unlink(tempPath_.c_str());
    }
}

void AtomicFile::write(const void* data, std::size_t size) {
    if (file_ == nullptr || failed_) {
        return;
    }
    if (size > 0 && std::fwrite(data, 1, size, file_) != size) {
        failed_ = true;
    }
}

void AtomicFile::commit(bool durable) {
    if (file_ == nullptr) {
        throw std::runtime_error("'" + path_ + "' was already written");
    }
    const bool ok = !failed_ && std::fflush(file_) == 0 && (!durable || ::fsync(::fileno(file_)) == 0);
    const int err = errno;
    std::fclose(file_);
    file_ = nullptr;
    if (!ok || std::rename(tempPath_.c_str(), path_.c_str()) != 0) {
        const int e = ok ? errno : err;
        ::unlink(tempPath_.c_str());
        throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(e));
    }
}

void AtomicFile::writeAll(const std::string& path, std::string_view content, bool durable) {
    AtomicFile f(path);
    f.write(content);
    f.commit(durable);
}

} // namespace dtf::base

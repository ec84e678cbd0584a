// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/FolderLock.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <unistd.h>

namespace dtf::base {

namespace {
std::string readAll(int fd) {
    std::string text;
    char buffer[256];
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) {
        text.append(buffer, static_cast<std::size_t>(n));
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
        text.pop_back();
    }
    return text;
}

/// "process 12 on host h": how a lock file begins when this process holds it.
std::string whoAmI() {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    return "process " + std::to_string(::getpid()) + " on host " + host;
}

std::string describeMe() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    ::gmtime_r(&now, &utc);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", &utc);
    return whoAmI() + " since " + when;
}
} // namespace

std::string FolderLock::pathIn(const std::string& folder) {
    return (std::filesystem::path(folder) / ".lock").string();
}

FolderLock::FolderLock(const std::string& folder) {
    const std::string path = pathIn(folder);
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        throw FolderLockError(folder + ": cannot create its lock file " + path + " (" + std::strerror(errno) +
                              ")");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        std::string who = readAll(fd_);
        ::close(fd_);
        fd_ = -1;
        if (error == EWOULDBLOCK) {
            throw FolderLockError(folder + " is in use by " + (who.empty() ? "another process" : who) +
                                  ": wait for it to end, or stop it first");
        }
        throw FolderLockError(folder + ": cannot lock " + path + " (" + std::strerror(error) + ")");
    }
    // Ours now: say who holds it.
    const std::string me = describeMe() + "\n";
    if (::ftruncate(fd_, 0) == 0) {
        ::lseek(fd_, 0, SEEK_SET);
        [[maybe_unused]] const ssize_t n = ::write(fd_, me.data(), me.size());
    }
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) {
        ::close(fd_); // releases the flock
    }
}

std::string FolderLock::holder(const std::string& folder) {
    const int fd = ::open(pathIn(folder).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        return {};
    }
    std::string who;
    if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
        who = readAll(fd);
        if (who.empty()) {
            who = "another process";
        }
    }
    ::close(fd);
    return who;
}

bool FolderLock::heldByThisProcess(const std::string& folder) {
    const std::string who = holder(folder);
    const std::string me = whoAmI() + " ";
    return who.compare(0, me.size(), me) == 0;
}

} // namespace dtf::base

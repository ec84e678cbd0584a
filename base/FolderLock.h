// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>
#include <string>

namespace dtf::base {

/// A folder that another process is working on.
class FolderLockError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Exclusive use of a folder by one process while it writes there (a design's run folder, an experiment
/// folder), so that two processes never write one run.
///
/// The lock is an flock() on `folder`/.lock, which the system releases when the holder's process ends in
/// any way (exit, kill -9, crash): a lock left by a dead process is no lock, with nothing to clean up.
/// The file also holds the holder's pid, host and start time, for the message the next process shows.
/// (flock is per open file: a second FolderLock on the same folder in the same process is refused too.)
class FolderLock {
public:
    /// Takes the lock at once or throws FolderLockError naming the folder and its holder. The folder must
    /// exist.
    explicit FolderLock(const std::string& folder);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    /// The lock file of a folder.
    static std::string pathIn(const std::string& folder);
    /// Who holds the folder's lock ("process 123 on host x since 2026-12-17 05:00:00 UTC"), or empty when
    /// nobody does.
    static std::string holder(const std::string& folder);
    /// Whether this process holds the folder's lock.
    static bool heldByThisProcess(const std::string& folder);

private:
    int fd_ = -1;
};

} // namespace dtf::base

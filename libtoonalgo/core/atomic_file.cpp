#include "toonalgo/core/atomic_file.h"

#include "toonalgo/core/error.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace toonalgo {
namespace {

std::string directoryOf(const std::string& path)
{
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

bool writeAll(int fd, std::string_view bytes)
{
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    return true;
}

std::string baseNameOf(const std::string& path)
{
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A name next to `path` that nothing uses: the brief name the finished file has before its rename.
// It carries the writer's process id, so that a later write can tell a dead writer's leftover.
std::string siblingName(const std::string& path)
{
    static std::mt19937_64 rng(std::random_device{}());
    char suffix[48];
    std::snprintf(suffix, sizeof suffix, ".tmp-%ld-%08llx", static_cast<long>(::getpid()),
                  static_cast<unsigned long long>(rng() & 0xffffffffULL));
    return path + suffix;
}

// A process killed between naming its temporary file and renaming it (or, without O_TMPFILE, while
// writing it) leaves `path.tmp-PID-…` behind; no signal handler can prevent that for SIGKILL. The next
// write of the same path removes such files whose writer no longer runs.
void removeDeadWritersTemporaries(const std::string& path)
{
    const std::string dir = directoryOf(path), prefix = baseNameOf(path) + ".tmp-";
    DIR* d = ::opendir(dir.c_str());
    if (!d) return;
    while (const dirent* e = ::readdir(d)) {
        const std::string name = e->d_name;
        if (name.compare(0, prefix.size(), prefix) != 0) continue;
        char* end = nullptr;
        const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
        if (pid <= 0 || !end || *end != '-' || pid == static_cast<long>(::getpid())) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
        std::remove((dir + "/" + name).c_str());
    }
    ::closedir(d);
}

// The mode the new file gets: the old file's, or what the umask allows for a new one.
mode_t modeFor(const std::string& path)
{
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

}  // namespace

// The bytes go to an unnamed file in the target's directory (O_TMPFILE): a process killed while
// writing leaves nothing behind, since the file has no name until it is complete and flushed. Then it
// is linked under a temporary name and renamed over `path` in one step, and the directory is flushed
// so the rename survives a power cut. A new file is linked under its own name directly, leaving no
// moment at all with a temporary name. Filesystems without O_TMPFILE get a named temporary file.
void writeFileAtomically(const std::string& path, std::string_view bytes)
{
    removeDeadWritersTemporaries(path);
    const mode_t mode = modeFor(path);
    const std::string dir = directoryOf(path);
    std::string tmp;
    bool named = false;
    int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, mode);
    if (fd < 0) {  // no O_TMPFILE here (or no such directory: the named file reports that)
        tmp = siblingName(path);
        fd = ::open(tmp.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, mode);
        if (fd < 0) throw Error("cannot write " + path + ": " + std::strerror(errno));
        named = true;
    }
    bool ok = writeAll(fd, bytes);
    int err = ok ? 0 : errno;
    if (ok && ::fchmod(fd, mode) != 0) ok = false, err = errno;  // O_TMPFILE applied the umask
    if (ok && ::fsync(fd) != 0) ok = false, err = errno;
    bool linkedInPlace = false;
    if (ok && !named) {
        char proc[64];
        std::snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
        if (::linkat(AT_FDCWD, proc, AT_FDCWD, path.c_str(), AT_SYMLINK_FOLLOW) == 0) {
            linkedInPlace = true;  // there was no file: it appears complete, under its name
        } else {
            tmp = siblingName(path);
            if (::linkat(AT_FDCWD, proc, AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) != 0) ok = false, err = errno;
            else named = true;
        }
    }
    if (::close(fd) != 0 && ok) ok = false, err = errno;
    if (ok && !linkedInPlace && std::rename(tmp.c_str(), path.c_str()) != 0) ok = false, err = errno;
    if (!ok) {
        if (named) std::remove(tmp.c_str());
        if (linkedInPlace) std::remove(path.c_str());
        throw Error("cannot write " + path + ": " + std::strerror(err));
    }
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
}

void replaceFileKeepingBackup(const std::string& path, std::string_view bytes)
{
    writeFileAtomically(path + ".bak", readFile(path));
    writeFileAtomically(path, bytes);
}

std::string readFile(const std::string& path)
{
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw Error("cannot read " + path + ": it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read " + path + ": " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw Error("cannot read " + path);
    return ss.str();
}

}  // namespace toonalgo

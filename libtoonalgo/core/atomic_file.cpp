#include "toonalgo/core/atomic_file.h"

#include "toonalgo/core/error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace toonalgo {

void writeFileAtomically(const std::string& path, std::string_view bytes)
{
    std::string tmpl = path + ".tmp-XXXXXX";
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) throw Error("cannot write " + path + ": " + std::strerror(errno));
    const char* p = bytes.data();
    size_t left = bytes.size();
    bool ok = true;
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            ok = false;
            break;
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    const int savedErrno = errno;
    ok = ok && ::fsync(fd) == 0;
    ::fchmod(fd, 0644);
    ok = (::close(fd) == 0) && ok;
    if (!ok || std::rename(tmpl.c_str(), path.c_str()) != 0) {
        const int err = ok ? errno : savedErrno;
        std::remove(tmpl.c_str());
        throw Error("cannot write " + path + ": " + std::strerror(err));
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

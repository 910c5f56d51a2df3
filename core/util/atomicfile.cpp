#include "util/atomicfile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace kg::core {
namespace {

Error ioError(const std::string& path, const std::string& what) {
    return Error{
        .code = ErrorCode::Io, .message = what + ": " + std::strerror(errno), .file = path};
}

bool writeAll(int fd, std::string_view content) {
    const char* data = content.data();
    size_t left = content.size();
    while (left > 0) {
        ssize_t n = ::write(fd, data, left);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        data += n;
        left -= static_cast<size_t>(n);
    }
    return true;
}

} // namespace

Status writeFileAtomically(const std::string& path, std::string_view content) {
    std::string temp = path + ".kgtmp-XXXXXX";
    int fd = ::mkstemp(temp.data());
    if (fd < 0)
        return ioError(path, "cannot create a temporary file beside it");
    bool written = writeAll(fd, content) && ::fsync(fd) == 0;
    int savedErrno = errno;
    ::fchmod(fd, 0644);
    bool closed = ::close(fd) == 0;
    if (!written || !closed) {
        ::unlink(temp.c_str());
        errno = savedErrno;
        return ioError(path, "cannot write");
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        Error error = ioError(path, "cannot replace");
        ::unlink(temp.c_str());
        return error;
    }
    return Done{};
}

Result<std::string> readWholeFile(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file)
        return ioError(path, "cannot open");
    std::string content;
    char buffer[1 << 16];
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0)
        content.append(buffer, n);
    bool failed = std::ferror(file) != 0;
    std::fclose(file);
    if (failed)
        return ioError(path, "cannot read");
    return content;
}

} // namespace kg::core

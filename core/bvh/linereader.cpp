#include "bvh/linereader.h"

#include <algorithm>
#include <cstring>
#include <sys/stat.h>

namespace kg::core {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// Index of the first '\n' or '\r' in text, or npos.
std::size_t findLineEnd(std::string_view text) {
    const char* data = text.data();
    for (std::size_t i = 0; i < text.size(); ++i)
        if (data[i] == '\n' || data[i] == '\r')
            return i;
    return std::string_view::npos;
}

} // namespace

LineReader::LineReader(std::string_view text) : m_text(text) {}

LineReader::LineReader(std::FILE* file, std::size_t chunkSize) : m_file(file), m_eof(false) {
    struct stat info {};
    if (::fstat(::fileno(file), &info) == 0 && info.st_size > 0)
        m_fileBytesLeft = static_cast<std::size_t>(info.st_size);
    // A small file gets a buffer its size (plus one byte, to see the end at once): clearing a
    // whole chunk of memory took most of the time of a command on a tiny file.
    constexpr std::size_t kSmallest = 4096;
    if (m_fileBytesLeft > 0 && m_fileBytesLeft < chunkSize)
        chunkSize = std::max(kSmallest, m_fileBytesLeft + 1);
    m_buffer.reserve(chunkSize);
}

std::size_t LineReader::bytesLeftEstimate() const {
    return m_text.size() + m_fileBytesLeft;
}

bool LineReader::refill() {
    // Keep the unread tail, then append the next chunk; grow only for lines longer than a chunk.
    std::size_t keep = m_text.size();
    if (keep > 0)
        std::memmove(m_buffer.data(), m_text.data(), keep);
    std::size_t capacity = m_buffer.capacity();
    if (keep * 2 > capacity)
        capacity *= 2;
    m_buffer.resize(capacity);
    std::size_t got = std::fread(m_buffer.data() + keep, 1, capacity - keep, m_file);
    if (got < capacity - keep) {
        m_eof = true;
        m_readFailed = std::ferror(m_file) != 0;
    }
    m_fileBytesLeft = got > m_fileBytesLeft ? 0 : m_fileBytesLeft - got;
    m_buffer.resize(keep + got);
    m_text = std::string_view(m_buffer.data(), m_buffer.size());
    return got > 0;
}

bool LineReader::next(std::string_view& line) {
    for (;;) {
        std::size_t end = findLineEnd(m_text);
        // A CR at the very end of the buffer may be the first half of a CRLF: look further.
        bool needMore =
            end == std::string_view::npos || (m_text[end] == '\r' && end + 1 == m_text.size());
        if (needMore && !m_eof) {
            refill();
            continue;
        }
        if (m_text.empty() && m_eof)
            return false;
        if (m_first) {
            m_first = false;
            if (m_text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
                m_text.remove_prefix(kByteOrderMark.size());
                continue;
            }
        }
        ++m_lineNumber;
        if (end == std::string_view::npos) {
            line = m_text;
            m_text = {};
            return true;
        }
        line = m_text.substr(0, end);
        std::size_t terminator =
            (m_text[end] == '\r' && end + 1 < m_text.size() && m_text[end + 1] == '\n') ? 2 : 1;
        m_text.remove_prefix(end + terminator);
        return true;
    }
}

} // namespace kg::core

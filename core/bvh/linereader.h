#pragma once
// Splits text into lines at LF, CRLF or a bare CR, from memory or streamed from a file in
// chunks, so that a large file is never held in memory whole.

#include <cstdio>
#include <string>
#include <string_view>

namespace kg::core {

class LineReader {
public:
    // Reads lines of `text`, which must outlive the reader.
    explicit LineReader(std::string_view text);
    // Streams lines from `file` (not owned), reading `chunkSize` bytes at a time.
    explicit LineReader(std::FILE* file, std::size_t chunkSize = 1 << 20);

    // The next line without its terminator; the view stays valid until the next call.
    // Returns false at the end of the input (or on a read error: see readFailed()).
    bool next(std::string_view& line);
    // 1-based number of the line last returned.
    int lineNumber() const { return m_lineNumber; }
    bool readFailed() const { return m_readFailed; }
    // Bytes not yet returned as lines, a bound used to refuse absurd sizes early.
    std::size_t bytesLeftEstimate() const;

private:
    bool refill();

    std::FILE* m_file = nullptr;
    std::string m_buffer;
    std::string_view m_text; // the unread text; points into m_buffer when streaming
    std::size_t m_fileBytesLeft = 0;
    bool m_eof = true;
    bool m_readFailed = false;
    bool m_first = true;
    int m_lineNumber = 0;
};

} // namespace kg::core

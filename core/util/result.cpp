#include "util/result.h"

namespace kg::core {

Error cancelledError(const std::string& file, int line) {
    return {.code = ErrorCode::Invalid, .message = "cancelled", .file = file, .line = line};
}

bool isCancelled(const Error& error) {
    return error.code == ErrorCode::Invalid && error.message == "cancelled";
}

Error syntaxError(const std::string& file, int line, int column, std::string message) {
    return Error{.code = ErrorCode::Syntax,
                 .message = std::move(message),
                 .file = file,
                 .line = line,
                 .column = column};
}

std::string Error::format(std::string_view severity) const {
    std::string out;
    if (!file.empty()) {
        out += file;
        out += ':';
        if (line > 0) {
            out += std::to_string(line);
            out += ':';
            if (column > 0) {
                out += std::to_string(column);
                out += ':';
            }
        }
        out += ' ';
    }
    if (!severity.empty()) {
        out += severity;
        out += ": ";
    }
    out += message;
    return out;
}

} // namespace kg::core

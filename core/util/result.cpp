#include "util/result.h"

namespace kg::core {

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

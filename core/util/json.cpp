#include "util/json.h"

#include "util/atomicfile.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace kg::core {
namespace {

// A parse error at byte `byte` of `text`, as file:line:column.
Error syntaxAt(std::string_view text, const std::string& file, std::size_t byte,
               const std::string& what) {
    // Turn the byte offset into a line and column.
    const std::size_t end = std::min<std::size_t>(byte > 0 ? byte - 1 : 0, text.size());
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    const std::size_t colon = what.find(": ", what.find("parse error"));
    const std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
    return syntaxError(file, line, column, "JSON: " + reason);
}

} // namespace

Result<nlohmann::json> parseJson(std::string_view text, const std::string& file) {
    return parseJson(text, file, nullptr);
}

Result<nlohmann::json> parseJson(std::string_view text, const std::string& file,
                                 const nlohmann::json::parser_callback_t& callback) {
    try {
        return nlohmann::json::parse(text.begin(), text.end(), callback);
    } catch (const nlohmann::json::parse_error& e) {
        return syntaxAt(text, file, e.byte, e.what());
    } catch (const nlohmann::json::exception& e) { // e.g. a number too large for a double
        return Error{
            .code = ErrorCode::Syntax, .message = std::string("JSON: ") + e.what(), .file = file};
    }
}

Result<nlohmann::json> parseJsonFile(const std::string& path,
                                     const nlohmann::json::parser_callback_t& callback) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Error{.code = ErrorCode::Io,
                     .message = std::string("cannot open: ") + std::strerror(errno),
                     .file = path};
    try {
        return nlohmann::json::parse(in, callback);
    } catch (const nlohmann::json::parse_error& e) {
        Result<std::string> text = readWholeFile(path); // only to say where
        return syntaxAt(text ? *text : std::string(), path, e.byte, e.what());
    } catch (const nlohmann::json::exception& e) {
        return Error{
            .code = ErrorCode::Syntax, .message = std::string("JSON: ") + e.what(), .file = path};
    }
}

std::string dumpJson(const nlohmann::json& json, int indent, char indentChar) {
    return json.dump(indent, indentChar, false, nlohmann::json::error_handler_t::replace);
}

Error jsonError(const std::string& file, const std::string& path, const std::string& message) {
    return Error{.code = ErrorCode::Value,
                 .message = (path.empty() ? std::string("/") : path) + ": " + message,
                 .file = file};
}

Result<std::string> requireString(const nlohmann::json& object, const char* key,
                                  const std::string& file, const std::string& path) {
    auto it = object.find(key);
    if (it == object.end())
        return jsonError(file, path, std::string("missing \"") + key + "\"");
    if (!it->is_string())
        return jsonError(file, path + "/" + key, "must be a string");
    return it->get<std::string>();
}

Result<long long> requireInteger(const nlohmann::json& object, const char* key,
                                 const std::string& file, const std::string& path) {
    auto it = object.find(key);
    if (it == object.end())
        return jsonError(file, path, std::string("missing \"") + key + "\"");
    if (!it->is_number_integer())
        return jsonError(file, path + "/" + key, "must be a whole number");
    return it->get<long long>();
}

Result<double> requireNumber(const nlohmann::json& object, const char* key, const std::string& file,
                             const std::string& path) {
    auto it = object.find(key);
    if (it == object.end())
        return jsonError(file, path, std::string("missing \"") + key + "\"");
    if (!it->is_number())
        return jsonError(file, path + "/" + key, "must be a number");
    return it->get<double>();
}

Result<long long> requireFormat(const nlohmann::json& root, std::string_view format,
                                long long maxVersion, const std::string& file) {
    if (!root.is_object())
        return jsonError(file, "", "must be a JSON object");
    Result<std::string> name = requireString(root, "format", file, "");
    if (!name)
        return name.error();
    if (*name != format)
        return jsonError(file, "/format",
                         "is \"" + *name + "\", expected \"" + std::string(format) + "\"");
    Result<long long> version = requireInteger(root, "version", file, "");
    if (!version)
        return version.error();
    if (*version < 1 || *version > maxVersion)
        return jsonError(file, "/version",
                         "version " + std::to_string(*version) +
                             " is not supported (this program reads 1 to " +
                             std::to_string(maxVersion) + "; a newer Kinetograph wrote it?)");
    return *version;
}

} // namespace kg::core

#pragma once
// Reading JSON files with errors that say where: syntax errors get a line and column, content
// errors name the JSON path ("/columns/L.thigh/distal").

#include "util/result.h"

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace kg::core {

// Parses JSON text; a syntax error names the file, line and column.
Result<nlohmann::json> parseJson(std::string_view text, const std::string& file);
// Reads a JSON file as a stream, so that its text is never held whole (a syntax error is placed
// by reading the file again).
Result<nlohmann::json> parseJsonFile(const std::string& path,
                                     const nlohmann::json::parser_callback_t& callback);
// The same, with nlohmann's parser callback (which may keep parts out of the result).
Result<nlohmann::json> parseJson(std::string_view text, const std::string& file,
                                 const nlohmann::json::parser_callback_t& callback);

// JSON text of `json`; `indent` < 0 for one line. Bytes that are not UTF-8 (a joint name in
// Latin-1, say) are written as U+FFFD rather than making the dump fail.
std::string dumpJson(const nlohmann::json& json, int indent = -1, char indentChar = ' ');

// An ErrorCode::Value error about the value at `path` in `file`.
Error jsonError(const std::string& file, const std::string& path, const std::string& message);

// Reads a required member of the given JSON type, or says what is missing or wrong.
Result<std::string> requireString(const nlohmann::json& object, const char* key,
                                  const std::string& file, const std::string& path);
Result<long long> requireInteger(const nlohmann::json& object, const char* key,
                                 const std::string& file, const std::string& path);
Result<double> requireNumber(const nlohmann::json& object, const char* key, const std::string& file,
                             const std::string& path);
// Checks "format" and "version": the name must match, the version must be 1..maxVersion.
Result<long long> requireFormat(const nlohmann::json& root, std::string_view format,
                                long long maxVersion, const std::string& file);

} // namespace kg::core

#pragma once
// The content hash that names a file's bytes (a score records its source's): bytes in, text out.

#include <string>
#include <string_view>

namespace kg::core {

// FNV-1a, 64 bits, of the bytes, as "fnv1a64:<16 hex digits>".
std::string contentHash(std::string_view bytes);

} // namespace kg::core

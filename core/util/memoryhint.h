#pragma once
// A hint to the kernel that a large buffer about to be filled may use huge pages: filling 100 MB
// of fresh 4 KiB pages costs more in page faults than parsing the text that fills them.

#include <cstddef>

namespace kg::core {

// Advises huge pages for the 2 MiB-aligned part of [data, data + bytes). Harmless no-op where
// the system does not support it; never fails.
void adviseHugePages(void* data, std::size_t bytes);

} // namespace kg::core

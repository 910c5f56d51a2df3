#include "util/memoryhint.h"

#include <cstdint>
#include <sys/mman.h>

namespace kg::core {

void adviseHugePages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t kHuge = 2u << 20;
    auto begin = reinterpret_cast<std::uintptr_t>(data);
    std::uintptr_t alignedBegin = (begin + kHuge - 1) & ~(kHuge - 1);
    std::uintptr_t alignedEnd = (begin + bytes) & ~(kHuge - 1);
    if (alignedEnd > alignedBegin)
        ::madvise(reinterpret_cast<void*>(alignedBegin), alignedEnd - alignedBegin, MADV_HUGEPAGE);
#endif
}

} // namespace kg::core

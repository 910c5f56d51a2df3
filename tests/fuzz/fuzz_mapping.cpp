// The joint-mapping reader on any bytes: never a crash; what it accepts writes and reads back.

#include "mapping/resolvedmapping.h"
#include "util/json.h"

#include <cstdlib>
#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace kg::core;
    Result<nlohmann::json> json =
        parseJson(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (!json)
        return 0;
    Result<JointMapping> mapping = mappingFromJson(*json, "fuzz.json");
    if (!mapping)
        return 0;
    Result<JointMapping> again = mappingFromJson(mappingToJson(*mapping), "again.json");
    if (!again || !(*again == *mapping))
        std::abort();
    return 0;
}

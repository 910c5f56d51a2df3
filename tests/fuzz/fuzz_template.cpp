// The conversion-template reader on any bytes: never a crash.

#include "synthesis/conversiontemplate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace kg::core;
    Result<ConversionTemplate> t = ConversionTemplate::parse(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
    if (t)
        (void)t->direction({Side::Left, BodyPart::Hand}, {Direction::Forward, Level::High});
    return 0;
}

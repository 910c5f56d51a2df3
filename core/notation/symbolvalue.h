#pragma once
// A symbol's value: direction (its shape) and level (its shading), written "direction/level"
// as docs/rules.md section 4 spells them.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace kg::core {

enum class Direction : std::uint8_t {
    Place,
    Forward,
    Backward,
    Left,
    Right,
    LeftForward,
    RightForward,
    LeftBackward,
    RightBackward
};
enum class Level : std::uint8_t { High, Middle, Low };

struct SymbolValue {
    Direction direction = Direction::Place;
    Level level = Level::Middle;
    friend bool operator==(const SymbolValue&, const SymbolValue&) = default;
};

std::string_view directionName(Direction direction); // "right_forward"
std::string_view levelName(Level level);             // "high"
std::string valueText(const SymbolValue& value);     // "right_forward/high"
// The inverse of valueText; nullopt when either part is unknown.
std::optional<SymbolValue> parseValue(std::string_view text);
// The azimuth of a horizontal direction in degrees (0 forward, +90 left, -90 right); 0 for place.
double directionAzimuth(Direction direction);
// The direction nearest to an azimuth in degrees (never Place).
Direction directionNearest(double azimuthDegrees);

} // namespace kg::core

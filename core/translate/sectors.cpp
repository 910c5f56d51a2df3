#include "translate/sectors.h"

#include <cmath>

namespace kg::core {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// Smallest angle between two azimuths, in degrees (0 to 180).
double azimuthDistance(double a, double b) {
    double d = std::fmod(std::fabs(a - b), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

} // namespace

SectorClassifier::SectorClassifier(const NotationSettings& settings)
    : m_level(settings.levelBoundaryDegrees), m_place(settings.placeBoundaryDegrees), m_h(settings.hysteresisDegrees) {}

SymbolValue SectorClassifier::plain(const PerformerVector& d, double referenceLength) const {
    const double length = std::sqrt(d.l * d.l + d.u * d.u + d.f * d.f);
    if (length < 1e-9 * referenceLength || length == 0.0)
        return {Direction::Place, Level::Middle};
    const double elevation = std::asin(std::fmax(-1.0, std::fmin(1.0, d.u / length))) * kDegrees;
    if (elevation > m_place)
        return {Direction::Place, Level::High};
    if (elevation < -m_place)
        return {Direction::Place, Level::Low};
    const Level level = elevation > m_level ? Level::High : (elevation < -m_level ? Level::Low : Level::Middle);
    return {directionNearest(std::atan2(d.l, d.f) * kDegrees), level};
}

bool SectorClassifier::outside(const SymbolValue& current, double azimuth, double elevation) const {
    if (current.direction == Direction::Place) {
        if (current.level == Level::High)
            return elevation < m_place - m_h;
        if (current.level == Level::Low)
            return elevation > -m_place + m_h;
        return true; // place/middle is a zero-length segment: it has no boundary to hold to
    }
    const double low = current.level == Level::High ? m_level : (current.level == Level::Low ? -m_place : -m_level);
    const double high = current.level == Level::High ? m_place : (current.level == Level::Low ? -m_level : m_level);
    return elevation > high + m_h || elevation < low - m_h ||
           azimuthDistance(azimuth, directionAzimuth(current.direction)) > 22.5 + m_h;
}

SymbolValue SectorClassifier::next(const SymbolValue& current, const PerformerVector& d, double referenceLength) const {
    const double length = std::sqrt(d.l * d.l + d.u * d.u + d.f * d.f);
    if (length < 1e-9 * referenceLength || length == 0.0)
        return {Direction::Place, Level::Middle};
    const double elevation = std::asin(std::fmax(-1.0, std::fmin(1.0, d.u / length))) * kDegrees;
    const double azimuth = std::atan2(d.l, d.f) * kDegrees;
    return outside(current, azimuth, elevation) ? plain(d, referenceLength) : current;
}

int nearestFacing(double azimuthDegrees) {
    long long k = std::llround(azimuthDegrees / 45.0) % 8;
    return static_cast<int>(k < 0 ? k + 8 : k);
}

int nextFacing(int current, double azimuthDegrees, double hysteresisDegrees) {
    return azimuthDistance(azimuthDegrees, current * 45.0) > 22.5 + hysteresisDegrees ? nearestFacing(azimuthDegrees)
                                                                                       : current;
}

} // namespace kg::core

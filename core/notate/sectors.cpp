#include "notate/sectors.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {
namespace {

constexpr double kRadians = 3.14159265358979323846 / 180.0;

// Smallest angle between two azimuths, in degrees (0 to 180).
double azimuthDistance(double a, double b) {
    double d = std::fmod(std::fabs(a - b), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

// sin of an elevation bound, clamped to the sphere (beyond +-90 degrees nothing is past it).
double sinBound(double degrees) {
    return degrees >= 90.0 ? 2.0 : (degrees <= -90.0 ? -2.0 : std::sin(degrees * kRadians));
}

// The sector of an azimuth given as a horizontal vector (l, f), by comparisons only: within
// 22.5 degrees of an axis, or else a diagonal (docs/rules.md section 4: boundaries at 22.5 + k*45;
// a vector exactly on a boundary counts as the diagonal).
Direction horizontalDirection(double l, double f) {
    constexpr double kTan = 0.41421356237309503; // tan(22.5 degrees) = sqrt(2) - 1
    const double al = std::fabs(l), af = std::fabs(f);
    if (al < af * kTan)
        return f >= 0 ? Direction::Forward : Direction::Backward;
    if (af < al * kTan)
        return l >= 0 ? Direction::Left : Direction::Right;
    if (f >= 0)
        return l >= 0 ? Direction::LeftForward : Direction::RightForward;
    return l >= 0 ? Direction::LeftBackward : Direction::RightBackward;
}

} // namespace

SectorClassifier::SectorClassifier(const NotationSettings& settings)
    : m_level(settings.levelBoundaryDegrees), m_place(settings.placeBoundaryDegrees),
      m_h(settings.hysteresisDegrees) {
    m_sinLevel = std::sin(m_level * kRadians);
    m_sinPlace = std::sin(m_place * kRadians);
    m_cosAzimuthLimit = std::cos((22.5 + m_h) * kRadians);
    const double bounds[3][2] = {
        {m_level, m_place}, {-m_level, m_level}, {-m_place, -m_level}}; // high, middle, low
    for (int level = 0; level < 3; ++level) {
        m_sinBelow[level] = sinBound(bounds[level][0] - m_h);
        m_sinAbove[level] = sinBound(bounds[level][1] + m_h);
    }
    for (std::size_t d = 0; d < m_centres.size(); ++d) {
        const double azimuth = directionAzimuth(static_cast<Direction>(d)) * kRadians;
        m_centres[d] = {std::sin(azimuth), std::cos(azimuth)};
    }
    m_sinLeaveHigh = sinBound(m_place - m_h);
    m_sinLeaveLow = sinBound(-m_place + m_h);
}

SymbolValue SectorClassifier::plain(const PerformerVector& d, double referenceLength) const {
    const double length = std::sqrt(d.l * d.l + d.u * d.u + d.f * d.f);
    if (length < 1e-9 * referenceLength || length == 0.0)
        return {Direction::Place, Level::Middle};
    const double sinElevation = d.u / length;
    if (sinElevation > m_sinPlace)
        return {Direction::Place, Level::High};
    if (sinElevation < -m_sinPlace)
        return {Direction::Place, Level::Low};
    const Level level = sinElevation > m_sinLevel
                            ? Level::High
                            : (sinElevation < -m_sinLevel ? Level::Low : Level::Middle);
    return {horizontalDirection(d.l, d.f), level};
}

bool SectorClassifier::outside(const SymbolValue& current, const PerformerVector& d,
                               double length) const {
    const double sinElevation = d.u / length;
    if (current.direction == Direction::Place) {
        if (current.level == Level::High)
            return sinElevation < m_sinLeaveHigh;
        if (current.level == Level::Low)
            return sinElevation > m_sinLeaveLow;
        return true; // place/middle is a zero-length segment: it has no boundary to hold to
    }
    const int level = static_cast<int>(current.level);
    if (sinElevation > m_sinAbove[level] || sinElevation < m_sinBelow[level])
        return true;
    // The azimuth is more than 22.5 + h from the sector's centre when the cosine of the angle
    // between the horizontal part and the centre direction falls below cos(22.5 + h).
    const double horizontal = std::sqrt(d.l * d.l + d.f * d.f);
    if (horizontal == 0.0)
        return azimuthDistance(0.0, directionAzimuth(current.direction)) > 22.5 + m_h;
    const auto [sinCentre, cosCentre] = m_centres[static_cast<std::size_t>(current.direction)];
    return (d.l * sinCentre + d.f * cosCentre) < m_cosAzimuthLimit * horizontal;
}

SymbolValue SectorClassifier::next(const SymbolValue& current, const PerformerVector& d,
                                   double referenceLength) const {
    const double length = std::sqrt(d.l * d.l + d.u * d.u + d.f * d.f);
    if (length < 1e-9 * referenceLength || length == 0.0)
        return {Direction::Place, Level::Middle};
    return outside(current, d, length) ? plain(d, referenceLength) : current;
}

RoomAxes::RoomAxes(UpAxis axis)
    : up(axis == UpAxis::Y ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1)),
      front(axis == UpAxis::Y ? glm::dvec3(0, 0, 1) : glm::dvec3(0, -1, 0)),
      left(glm::cross(up, front)) {}

FacingTracker::FacingTracker(const RoomAxes& room, double hysteresisDegrees)
    : m_room(room), m_cosLimit(std::cos((22.5 + hysteresisDegrees) * kRadians)) {
    for (int k = 0; k < 8; ++k)
        m_directions[static_cast<std::size_t>(k)] = {std::cos(k * 45.0 * kRadians),
                                                     std::sin(k * 45.0 * kRadians)};
}

int FacingTracker::next(const glm::dvec3& leftHip, const glm::dvec3& rightHip, bool first) {
    const glm::dvec3 across = leftHip - rightHip;
    glm::dvec3 forward = glm::cross(across, m_room.up);
    forward -= m_room.up * glm::dot(forward, m_room.up);
    const double width = glm::length(across);
    const double length = glm::length(forward);
    if (length >= 1e-6 * width && width > 0.0)
        m_raw = {glm::dot(forward, m_room.front) / length, glm::dot(forward, m_room.left) / length};
    if (first || dot(m_directions[static_cast<std::size_t>(m_k)]) < m_cosLimit)
        m_k = nearest();
    return m_k;
}

int FacingTracker::nearest() const {
    int best = 0;
    for (int k = 1; k < 8; ++k)
        if (dot(m_directions[static_cast<std::size_t>(k)]) >
            dot(m_directions[static_cast<std::size_t>(best)]))
            best = k;
    return best;
}

} // namespace kg::core

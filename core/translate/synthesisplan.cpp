#include "translate/synthesisplan.h"

#include "kinematics/posesolve.h"
#include "translate/conversiontemplate.h"
#include "translate/sectors.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {
namespace {

// The source's own movement may wander this far from the template direction inside a changed
// symbol: well inside a 45-degree sector even with the 5-degree hysteresis.
constexpr double kLifeDegrees = 10.0;

// Quintic smoothstep: zero velocity and acceleration at both ends, so a blend starts and ends
// without a jump in velocity.
double smootherStep(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return t * t * t * (t * (t * 6 - 15) + 10);
}

glm::dvec3 slerp(const glm::dvec3& a, const glm::dvec3& b, double t) {
    const double cosine = std::clamp(glm::dot(a, b), -1.0, 1.0);
    const double angle = std::acos(cosine);
    if (angle < 1e-12)
        return a;
    glm::dvec3 axis = glm::cross(a, b);
    if (glm::length(axis) < 1e-12) // opposite directions: turn through any perpendicular
        axis = glm::cross(a, std::fabs(a.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0));
    axis = glm::normalize(axis);
    const double turn = angle * t;
    return a * std::cos(turn) + glm::cross(axis, a) * std::sin(turn) +
           axis * glm::dot(axis, a) * (1 - std::cos(turn));
}

bool sameSymbol(const Symbol& a, const Symbol& b) {
    return a.start == b.start && a.duration == b.duration && a.value == b.value;
}

// Whether `d` (performer frame, unit) lies in the sector of `value` with more than `margin`
// degrees to each of its boundaries, so that hysteresis cannot keep an earlier label there.
bool wellInside(const glm::dvec3& d, const SymbolValue& value, const NotationSettings& settings,
                double margin) {
    constexpr double kDegrees = 180.0 / 3.14159265358979323846;
    const double e = std::asin(std::clamp(d.y, -1.0, 1.0)) * kDegrees;
    const double place = settings.placeBoundaryDegrees, level = settings.levelBoundaryDegrees;
    if (value.direction == Direction::Place)
        return value.level == Level::High
                   ? e > place + margin
                   : (value.level == Level::Low ? e < -place - margin : false);
    const double low =
        value.level == Level::High ? level : (value.level == Level::Low ? -place : -level);
    const double high =
        value.level == Level::High ? place : (value.level == Level::Low ? -level : level);
    if (e < low + margin || e > high - margin)
        return false;
    double off = std::fabs(std::atan2(d.x, d.z) * kDegrees - directionAzimuth(value.direction));
    off = off > 180.0 ? 360.0 - off : off;
    return off < 22.5 - margin;
}

// The held direction of a gap: the last frame of the piece before it whose plain label is that
// piece's value (so the gap reads as that symbol held longer), else its template direction;
// moved toward the template direction as far as needed to sit well inside the sector (a held
// direction on a boundary would let hysteresis keep whatever label came before it).
glm::dvec3 lastReached(const PlanPiece& before, const ColumnPlan& plan, const ColumnSource& source,
                       const SymbolValue& value, const ConversionTemplate& conversion,
                       const SectorClassifier& classify, const NotationSettings& settings) {
    const std::optional<glm::dvec3> centre = conversion.direction(source.key, value);
    glm::dvec3 reached =
        centre.value_or(source.performerDirection[static_cast<size_t>(before.end - 1)]);
    for (std::int64_t f = before.end - 1; f >= before.first && f >= before.end - 64; --f) {
        const glm::dvec3 d =
            plan.wanted(f, source).value_or(source.performerDirection[static_cast<size_t>(f)]);
        if (classify.plain({d.x, d.y, d.z}, 1.0) == value) {
            reached = d;
            break;
        }
    }
    if (!centre)
        return reached;
    const double margin = settings.hysteresisDegrees + 2.0;
    for (int step = 0; step <= 10; ++step) {
        const glm::dvec3 d = slerp(reached, *centre, step / 10.0);
        if (wellInside(d, value, settings, margin))
            return d;
    }
    return *centre;
}
} // namespace

std::int64_t firstFrameAt(std::int64_t tick, int framesPerBeat) {
    std::int64_t f = std::max<std::int64_t>(0, tick * framesPerBeat / kTicksPerBeat - 1);
    while (frameTick(f, framesPerBeat) < tick)
        ++f;
    while (f > 0 && frameTick(f - 1, framesPerBeat) >= tick)
        --f;
    return f;
}

std::optional<glm::dvec3> ColumnPlan::wanted(std::int64_t frame, const ColumnSource& source) const {
    auto it = std::upper_bound(pieces.begin(), pieces.end(), frame,
                               [](std::int64_t f, const PlanPiece& p) { return f < p.first; });
    if (it == pieces.begin())
        return std::nullopt;
    const std::size_t i = static_cast<std::size_t>(it - pieces.begin()) - 1;
    auto own = [&](const PlanPiece& piece, std::int64_t f) -> glm::dvec3 {
        const glm::dvec3& src =
            source.performerDirection[static_cast<size_t>(std::clamp<std::int64_t>(
                f, 0, static_cast<std::int64_t>(source.performerDirection.size()) - 1))];
        if (piece.kind == PlanPiece::Kind::Source)
            return src;
        if (piece.kind == PlanPiece::Kind::Hold)
            return piece.direction;
        // Target: the source's movement turned into the new sector, kept near its centre.
        const glm::dvec3 turned = piece.turn * src;
        const double angle = std::acos(std::clamp(glm::dot(turned, piece.direction), -1.0, 1.0)) *
                             180.0 / 3.14159265358979323846;
        return angle <= kLifeDegrees ? turned
                                     : slerp(piece.direction, turned, kLifeDegrees / angle);
    };
    // A blend across a boundary between two pieces that are not both Source.
    auto blend = [&](std::size_t before, std::size_t after) -> std::optional<glm::dvec3> {
        const PlanPiece& p = pieces[before];
        const PlanPiece& q = pieces[after];
        if (p.kind == PlanPiece::Kind::Source && q.kind == PlanPiece::Kind::Source)
            return std::nullopt;
        const std::int64_t half =
            std::min({blendFrames, (p.end - p.first) / 2, (q.end - q.first) / 2});
        const std::int64_t boundary = q.first;
        if (half <= 0 || frame < boundary - half || frame >= boundary + half)
            return std::nullopt;
        const double t = smootherStep((static_cast<double>(frame - (boundary - half)) + 0.5) /
                                      static_cast<double>(2 * half));
        if (q.kind != PlanPiece::Kind::Source || !conversion)
            return slerp(own(p, frame), own(q, frame), t);
        // Into the source: by way of the centre of the source's label where the blend ends, then
        // out to the source itself, so the label has changed to the source's when the copy starts
        // (a source direction near a boundary would otherwise keep the label the blend brought).
        const std::int64_t landing = std::min<std::int64_t>(
            boundary + half, static_cast<std::int64_t>(source.label.size()) - 1);
        const std::optional<glm::dvec3> centre =
            conversion->direction(source.key, source.label[static_cast<size_t>(landing)]);
        if (!centre)
            return slerp(own(p, frame), own(q, frame), t);
        return t < 0.5 ? slerp(own(p, frame), *centre, smootherStep(2 * t))
                       : slerp(*centre, own(q, frame), smootherStep(2 * t - 1));
    };
    if (i > 0)
        if (auto d = blend(i - 1, i))
            return d;
    if (i + 1 < pieces.size())
        if (auto d = blend(i, i + 1))
            return d;
    if (pieces[i].kind == PlanPiece::Kind::Source)
        return std::nullopt;
    return own(pieces[i], frame);
}

std::vector<std::pair<std::int64_t, std::int64_t>> ColumnPlan::touchedRanges() const {
    std::vector<std::pair<std::int64_t, std::int64_t>> out;
    for (const PlanPiece& p : pieces) {
        if (p.kind == PlanPiece::Kind::Source)
            continue;
        const std::int64_t first = std::max<std::int64_t>(0, p.first - blendFrames);
        const std::int64_t end = p.end + blendFrames;
        if (!out.empty() && first <= out.back().second)
            out.back().second = std::max(out.back().second, end);
        else
            out.push_back({first, end});
    }
    return out;
}

ColumnPlan planColumn(const ColumnSource& source, const std::vector<Symbol>& sourceSymbols,
                      const ScoreColumn* edited, const Score& sourceNotation,
                      const ConversionTemplate& conversion) {
    ColumnPlan plan;
    plan.conversion = &conversion;
    const NotationSettings& settings = sourceNotation.settings;
    const auto frames = static_cast<std::int64_t>(source.performerDirection.size());
    // Half a grid step, less a frame, so that whatever happens in a blend snaps to its boundary.
    const double gridFrames = static_cast<double>(settings.framesPerBeat) / settings.subdivision;
    plan.blendFrames =
        std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((gridFrames - 1.0) / 2.0)));
    const std::vector<Symbol>& symbols = edited ? edited->symbols : sourceSymbols;
    const SectorClassifier classify(settings);
    std::int64_t cursor = 0;
    auto add = [&](PlanPiece piece) {
        if (piece.end <= piece.first)
            return;
        if (!plan.pieces.empty() && piece.kind == PlanPiece::Kind::Source &&
            plan.pieces.back().kind == PlanPiece::Kind::Source) {
            plan.pieces.back().end = piece.end;
            return;
        }
        plan.pieces.push_back(piece);
    };
    auto addGap = [&](std::int64_t end) {
        if (end <= cursor)
            return;
        PlanPiece hold{PlanPiece::Kind::Hold,       cursor, end, {}, glm::dmat3(1.0),
                       source.performerDirection[0]};
        if (!plan.pieces.empty()) {
            const PlanPiece& before = plan.pieces.back();
            // The value the piece before showed: its symbol's value (the last symbol of a Source
            // run).
            const Symbol* last = nullptr;
            for (const Symbol& s : symbols)
                if (firstFrameAt(s.start, settings.framesPerBeat) < before.end)
                    last = &s;
            hold.value = last ? last->value : before.value;
            hold.direction =
                lastReached(before, plan, source, hold.value, conversion, classify, settings);
        } else {
            hold.value =
                classify.plain({hold.direction.x, hold.direction.y, hold.direction.z}, 1.0);
        }
        add(hold);
        cursor = end;
    };
    for (const Symbol& s : symbols) {
        const std::int64_t first = std::min(firstFrameAt(s.start, settings.framesPerBeat), frames);
        const std::int64_t end = std::min(firstFrameAt(s.end(), settings.framesPerBeat), frames);
        addGap(first);
        const bool unchanged = std::any_of(sourceSymbols.begin(), sourceSymbols.end(),
                                           [&](const Symbol& o) { return sameSymbol(o, s); });
        std::optional<glm::dvec3> templ = conversion.direction(source.key, s.value);
        if (unchanged || !templ || end <= first) {
            add({PlanPiece::Kind::Source, first, end, s.value, glm::dmat3(1.0), {0, 0, 1}});
        } else {
            glm::dvec3 mean(0.0);
            for (std::int64_t f = first; f < end; ++f)
                mean += source.performerDirection[static_cast<size_t>(f)];
            const glm::dmat3 turn =
                glm::length(mean) > 1e-9 ? rotationBetween(mean, *templ) : glm::dmat3(1.0);
            add({PlanPiece::Kind::Target, first, end, s.value, turn, *templ});
        }
        cursor = std::max(cursor, end);
    }
    addGap(frames);
    return plan;
}

} // namespace kg::core

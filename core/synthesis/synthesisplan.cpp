#include "synthesis/synthesisplan.h"

#include "kinematics/posesolve.h"
#include "notate/sectors.h"
#include "synthesis/blendmemo.h"
#include "synthesis/conversiontemplate.h"
#include "synthesis/synthesisblend.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {
namespace {

// The source's own movement may wander this far from the template direction inside a changed
// symbol: well inside a 45-degree sector even with the 5-degree hysteresis.
constexpr double kLifeDegrees = 10.0;

} // namespace

glm::dvec3 intoSector(const glm::dvec3& d, const ColumnKey& key, const SymbolValue& value,
                      const ConversionTemplate& conversion, const NotationSettings& settings) {
    return intoSectorBy(d, key, value, conversion, settings, settings.hysteresisDegrees + 2.0, 10);
}

glm::dvec3 intoSectorBy(const glm::dvec3& d, const ColumnKey& key, const SymbolValue& value,
                        const ConversionTemplate& conversion, const NotationSettings& settings,
                        double margin, int steps) {
    const std::optional<glm::dvec3> centre = conversion.direction(key, value);
    if (!centre)
        return d;
    for (int step = 0; step <= steps; ++step) {
        const glm::dvec3 moved = slerp(d, *centre, step / static_cast<double>(steps));
        if (wellInside(moved, value, settings, margin))
            return moved;
    }
    return *centre;
}

namespace {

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
    return intoSector(reached, source.key, value, conversion, settings);
}
} // namespace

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

glm::dvec3 ColumnPlan::pieceDirection(const PlanPiece& piece, std::int64_t frame,
                                      const ColumnSource& source) const {
    const glm::dvec3& src = source.performerDirection[static_cast<size_t>(std::clamp<std::int64_t>(
        frame, 0, static_cast<std::int64_t>(source.performerDirection.size()) - 1))];
    if (piece.kind == PlanPiece::Kind::Source)
        return src;
    if (piece.kind == PlanPiece::Kind::Hold)
        return piece.direction;
    // Target: the source's movement turned into the new sector, kept near its centre.
    const glm::dvec3 turned = piece.turn * src;
    const double angle = std::acos(std::clamp(glm::dot(turned, piece.direction), -1.0, 1.0)) *
                         180.0 / 3.14159265358979323846;
    return angle <= kLifeDegrees ? turned : slerp(piece.direction, turned, kLifeDegrees / angle);
}

glm::dvec3 ColumnPlan::blendDirection(std::size_t after, std::int64_t frame,
                                      const ColumnSource& source) const {
    const PlanPiece& p = pieces[after - 1];
    const PlanPiece& q = pieces[after];
    const double t = blendShare((static_cast<double>(frame - q.blendFirst) + 0.5) /
                                    static_cast<double>(q.blendEnd - q.blendFirst),
                                q.blendMiddle, q.blendSharpness);
    const glm::dvec3 from = pieceDirection(p, frame, source);
    const glm::dvec3 to = pieceDirection(q, frame, source);
    if (!q.viaCentre)
        return slerp(from, to, t);
    return t < 0.5 ? slerp(from, q.centre, smootherStep(2 * t))
                   : slerp(q.centre, to, smootherStep(2 * t - 1));
}

std::optional<glm::dvec3> ColumnPlan::wanted(std::int64_t frame, const ColumnSource& source) const {
    auto it = std::upper_bound(pieces.begin(), pieces.end(), frame,
                               [](std::int64_t f, const PlanPiece& p) { return f < p.first; });
    if (it == pieces.begin())
        return std::nullopt;
    const std::size_t i = static_cast<std::size_t>(it - pieces.begin()) - 1;
    if (i > 0 && frame < pieces[i].blendEnd)
        return blendDirection(i, frame, source);
    if (i + 1 < pieces.size() && frame >= pieces[i + 1].blendFirst &&
        pieces[i + 1].blendFirst < pieces[i + 1].blendEnd)
        return blendDirection(i + 1, frame, source);
    if (pieces[i].kind == PlanPiece::Kind::Source)
        return std::nullopt;
    return pieceDirection(pieces[i], frame, source);
}

std::vector<std::pair<std::int64_t, std::int64_t>> ColumnPlan::touchedRanges() const {
    std::vector<std::pair<std::int64_t, std::int64_t>> out;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PlanPiece& p = pieces[i];
        if (p.kind == PlanPiece::Kind::Source)
            continue;
        const std::int64_t first = std::min(p.first, p.blendFirst);
        const std::int64_t end =
            i + 1 < pieces.size() ? std::max(p.end, pieces[i + 1].blendEnd) : p.end;
        if (!out.empty() && first <= out.back().second)
            out.back().second = std::max(out.back().second, end);
        else
            out.push_back({first, end});
    }
    return out;
}

namespace {

bool isSource(const PlanPiece& p) {
    return p.kind == PlanPiece::Kind::Source;
}

} // namespace

// A frame's direction comes from the piece over it, the blend into that piece and the blend
// into the next one. Equal pieces at the front and at the back of both plans want the same;
// two Source pieces that only end (or begin) elsewhere want the source's own directions over
// the frames they share, outside their blends.
std::optional<std::pair<std::int64_t, std::int64_t>> framesThatDiffer(const ColumnPlan& a,
                                                                      const ColumnPlan& b) {
    const std::vector<PlanPiece>& x = a.pieces;
    const std::vector<PlanPiece>& y = b.pieces;
    std::size_t i = 0;
    while (i < x.size() && i < y.size() && x[i] == y[i])
        ++i;
    if (i == x.size() && i == y.size())
        return std::nullopt;
    if (i == x.size() || i == y.size()) // cannot happen: both plans cover every frame
        return std::pair{std::int64_t{0}, std::max(x.back().end, y.back().end)};
    std::int64_t first = std::min({x[i].first, x[i].blendFirst, y[i].first, y[i].blendFirst});
    if (isSource(x[i]) && isSource(y[i]) && x[i].first == y[i].first &&
        chosenBlend(x[i]) == chosenBlend(y[i])) {
        first = std::min(x[i].end, y[i].end);
        for (const std::vector<PlanPiece>* p : {&x, &y})
            if (i + 1 < p->size())
                first = std::min(first, (*p)[i + 1].blendFirst);
    }
    std::size_t ix = x.size() - 1, iy = y.size() - 1;
    while (ix > i && iy > i && x[ix] == y[iy])
        --ix, --iy;
    // The blend into the piece after the last differing one turns from it.
    std::int64_t end = std::max(x[ix].end, y[iy].end);
    if (ix + 1 < x.size())
        end = std::max({end, x[ix + 1].blendEnd, y[iy + 1].blendEnd});
    if (isSource(x[ix]) && isSource(y[iy]) && x[ix].end == y[iy].end)
        end = std::max({x[ix].first, y[iy].first, x[ix].blendEnd, y[iy].blendEnd});
    return std::pair{std::min(first, end), end};
}

namespace {

// Builds one column's plan piece by piece, from the first frame to the last.
class PlanBuilder {
public:
    PlanBuilder(const ColumnSource& source, const std::vector<Symbol>& sourceSymbols,
                const std::vector<Symbol>& symbols, const NotationSettings& settings,
                const ConversionTemplate& conversion, BlendMemo* memo,
                const std::vector<TickSpan>& supported)
        : m_source(source), m_sourceSymbols(sourceSymbols), m_symbols(symbols),
          m_supported(supported), m_settings(settings), m_conversion(conversion),
          m_classify(settings), m_context{.source = &source,
                                          .settings = &settings,
                                          .classify = &m_classify,
                                          .symbols = &symbols,
                                          .memo = memo,
                                          .supported = &supported},
          m_frames(static_cast<std::int64_t>(source.performerDirection.size())) {
        m_plan.conversion = &conversion;
        m_plan.reach = blendReach(settings);
    }

    ColumnPlan build() {
        for (const Symbol& s : m_symbols)
            addSymbol(s);
        addGap(m_frames);
        settlePending();
        return std::move(m_plan);
    }

private:
    void settlePending() {
        if (m_blendPending)
            chooseBlend(m_plan, m_plan.pieces.size() - 1, m_context);
        m_blendPending = false;
    }

    // A blend is chosen once both its pieces are whole: a Source piece grows while the symbols
    // after it are unchanged too, so the blend into it waits until something else follows.
    void add(const PlanPiece& piece) {
        if (piece.end <= piece.first)
            return;
        std::vector<PlanPiece>& pieces = m_plan.pieces;
        if (!pieces.empty() && piece.kind == PlanPiece::Kind::Source &&
            pieces.back().kind == PlanPiece::Kind::Source) {
            pieces.back().end = piece.end;
            pieces.back().value = piece.value;
            return;
        }
        settlePending();
        pieces.push_back(piece);
        if (pieces.size() == 1)
            m_context.startValue = piece.value;
        else if (piece.kind == PlanPiece::Kind::Source)
            m_blendPending = true;
        else
            chooseBlend(m_plan, pieces.size() - 1, m_context);
    }

    // A gap in a leg's column where that leg supports is the standing leg of the source: copied
    // (the planted foot's own synthesis follows the support columns). Elsewhere a gap holds.
    void addGap(std::int64_t end) {
        // The spans are sorted and apart: from the first that ends after the cursor, until one
        // begins at the gap's end (a walk's column has hundreds of gaps and of spans).
        auto span =
            std::partition_point(m_supported.begin(), m_supported.end(), [&](const TickSpan& s) {
                return firstFrameAt(s.end, m_settings) <= m_cursor;
            });
        for (; span != m_supported.end() && firstFrameAt(span->begin, m_settings) < end; ++span) {
            const std::int64_t first = std::max(m_cursor, firstFrameAt(span->begin, m_settings));
            const std::int64_t last = std::min(end, firstFrameAt(span->end, m_settings));
            if (last <= first)
                continue;
            addHold(first);
            add({PlanPiece::Kind::Source,
                 first,
                 last,
                 m_source.label[static_cast<size_t>(first)],
                 glm::dmat3(1.0),
                 {0, 0, 1}});
            m_cursor = m_stoodUntil = last;
        }
        addHold(end);
    }

    void addHold(std::int64_t end) {
        if (end <= m_cursor)
            return;
        PlanPiece hold{PlanPiece::Kind::Hold,         m_cursor, end, {}, glm::dmat3(1.0),
                       m_source.performerDirection[0]};
        settlePending(); // the held direction is the one the piece before reaches
        const bool afterStanding = m_cursor > 0 && m_cursor == m_stoodUntil;
        holdWhatCameBefore(hold);
        // After a stand, copied only where the capture's leg is free too: a copy of its standing
        // leg would put the foot down where the score lifts it.
        if (readsAs(hold.first, hold.end, hold.value) &&
            (!afterStanding || sourceLegFree(hold.first, hold.end)))
            hold.kind = PlanPiece::Kind::Source; // the capture holds it there already
        add(hold);
        m_cursor = end;
    }

    // What a gap holds: what the piece before it reached, or at the start the starting position.
    void holdWhatCameBefore(PlanPiece& hold) const {
        if (m_cursor > 0 && m_cursor == m_stoodUntil) {
            // Right after the leg stood: it stays as it stood (the source's last frame on the
            // support), not at a symbol written before the stand. A gesture written into one
            // column of a standing leg leaves the others where they were.
            const auto f = static_cast<std::size_t>(m_cursor - 1);
            hold.value = m_source.label[f];
            hold.direction = intoSector(m_source.performerDirection[f], m_source.key, hold.value,
                                        m_conversion, m_settings);
        } else if (!m_plan.pieces.empty()) {
            const PlanPiece& before = m_plan.pieces.back();
            // The value the piece before showed: its symbol's value (the last symbol of a Source
            // run).
            const Symbol* last = nullptr;
            for (const Symbol& s : m_symbols)
                if (firstFrameAt(s.start, m_settings) < before.end)
                    last = &s;
            hold.value = last ? last->value : before.value;
            hold.direction = lastReached(before, m_plan, m_source, hold.value, m_conversion,
                                         m_classify, m_settings);
        } else if (!m_sourceSymbols.empty()) {
            // The starting position: frame 0, in the sector the notation gives it (frame 0's own
            // label may be a run too short to be kept, such as a T-pose's single frame).
            hold.value = m_sourceSymbols.front().value;
            hold.direction =
                intoSector(hold.direction, m_source.key, hold.value, m_conversion, m_settings);
        } else {
            hold.value =
                m_classify.plain({hold.direction.x, hold.direction.y, hold.direction.z}, 1.0);
        }
    }

    void addSymbol(const Symbol& s) {
        const std::int64_t first = std::min(firstFrameAt(s.start, m_settings), m_frames);
        const std::int64_t end = std::min(firstFrameAt(s.end(), m_settings), m_frames);
        addGap(first);
        // The source's symbols are in order of start: the one that could equal s is found.
        auto same =
            std::lower_bound(m_sourceSymbols.begin(), m_sourceSymbols.end(), s.start,
                             [](const Symbol& o, std::int64_t start) { return o.start < start; });
        const bool unchanged = (same != m_sourceSymbols.end() && sameWriting(*same, s)) ||
                               readsAs(first, end, s.value);
        std::optional<glm::dvec3> templ = m_conversion.direction(m_source.key, s.value);
        if (unchanged || !templ || end <= first) {
            add({PlanPiece::Kind::Source, first, end, s.value, glm::dmat3(1.0), {0, 0, 1}});
        } else {
            glm::dvec3 mean(0.0);
            for (std::int64_t f = first; f < end; ++f)
                mean += m_source.performerDirection[static_cast<size_t>(f)];
            const glm::dmat3 turn =
                glm::length(mean) > 1e-9 ? rotationBetween(mean, *templ) : glm::dmat3(1.0);
            add({PlanPiece::Kind::Target, first, end, s.value, turn, *templ});
        }
        m_cursor = std::max(m_cursor, end);
    }

    // Whether the source's frames [first, end) already read as `value`, every one of them: a
    // symbol given another length or place that the capture's motion there already shows needs
    // no new motion (turned onto its sector's centre, a resting limb would move). After a piece
    // that is not the source's the first frame must also lie well inside the sector, or the
    // blend from that piece could leave the label it had there (hysteresis).
    bool readsAs(std::int64_t first, std::int64_t end, const SymbolValue& value) const {
        if (end <= first)
            return false;
        const bool afterSource = m_plan.pieces.empty() || isSource(m_plan.pieces.back());
        if (!afterSource &&
            !wellInside(m_source.performerDirection[static_cast<std::size_t>(first)], value,
                        m_settings, m_settings.hysteresisDegrees + 2.0))
            return false;
        for (std::int64_t f = first; f < end; ++f)
            if (!(m_source.label[static_cast<std::size_t>(f)] == value))
                return false;
        return true;
    }

    bool sourceLegFree(std::int64_t first, std::int64_t end) const {
        const std::vector<char>& stands = m_source.legStands;
        return stands.empty() ||
               std::none_of(stands.begin() + first, stands.begin() + end, [](char c) { return c; });
    }

    const ColumnSource& m_source;
    const std::vector<Symbol>& m_sourceSymbols;
    const std::vector<Symbol>& m_symbols;
    const std::vector<TickSpan>& m_supported;
    const NotationSettings& m_settings;
    const ConversionTemplate& m_conversion;
    const SectorClassifier m_classify;
    BlendContext m_context;
    const std::int64_t m_frames;
    ColumnPlan m_plan;
    std::int64_t m_cursor = 0;
    std::int64_t m_stoodUntil = -1; // the end of the last supported stretch copied
    bool m_blendPending = false;
};

} // namespace

ColumnPlan planColumn(const ColumnSource& source, const std::vector<Symbol>& sourceSymbols,
                      const ScoreColumn* edited, const Score& sourceNotation,
                      const ConversionTemplate& conversion, BlendMemo* memo,
                      const std::vector<TickSpan>& supported) {
    if (memo)
        memo->beginPlan();
    ColumnPlan plan = PlanBuilder(source, sourceSymbols, edited ? edited->symbols : sourceSymbols,
                                  sourceNotation.settings, conversion, memo, supported)
                          .build();
    if (memo)
        memo->endPlan();
    return plan;
}

} // namespace kg::core

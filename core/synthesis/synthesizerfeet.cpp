// The synthesizer's legs (docs/supports.md section 7): the body moved by the weight's plan, the
// feet planted or aimed by two-bone inverse kinematics, and a free foot kept off the floor where
// the score does not put it there.

#include "kinematics/posesolve.h"
#include "kinematics/twobone.h"
#include "synthesis/synthesizercolumn.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace kg::core {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;
// How far a leg column must turn from the capture's direction to carry its foot away.
constexpr double kCarryingDegrees = 2.0;

// How many degrees `d` (performer frame, unit) can be raised toward the vertical, its azimuth
// kept, staying in its level band `margin` short of the band's upper boundary (so that the
// notator reads the label it had, hysteresis or not). None for a direction that is nearly
// vertical (no azimuth to raise it along) or at place high.
double raiseRoom(const glm::dvec3& d, const NotationSettings& settings, double margin) {
    if (std::hypot(d.x, d.z) < std::sin(2.0 / kDegrees))
        return 0.0;
    const double e = std::asin(std::clamp(d.y, -1.0, 1.0)) * kDegrees;
    const double place = settings.placeBoundaryDegrees, level = settings.levelBoundaryDegrees;
    for (double upper : {-place, -level, level, place})
        if (e < upper)
            return std::max(0.0, upper - margin - e);
    return 0.0;
}

// `d` raised by `degrees` in its vertical plane.
glm::dvec3 raised(const glm::dvec3& d, double degrees) {
    const glm::dvec3 flat = glm::normalize(glm::dvec3(d.x, 0.0, d.z));
    const double e = std::asin(std::clamp(d.y, -1.0, 1.0)) + degrees / kDegrees;
    return flat * std::cos(e) + glm::dvec3(0.0, std::sin(e), 0.0);
}

} // namespace

void Synthesizer::placeFeet(std::int64_t frame) {
    const auto f = static_cast<std::size_t>(frame);
    const auto mover = static_cast<std::size_t>(m_weight->mover);
    m_translation[mover] += m_weightPlan.shiftAt(frame);
    solveFrom(m_weight->mover);
    // A foot only lifted clear of the floor is left to keepAboveFloor, which raises the leg's
    // edited columns first (their labels kept) and solves the leg only for what is missing.
    for (int side = 0; side < 2; ++side)
        if (!m_weightPlan.follows(side, f) &&
            !m_weightPlan.onlyLifts(side, frame, m_weight->room.up))
            placeFoot(side, frame);
}

bool Synthesizer::legMoved(const Wanted& wanted, int side) const {
    const Side key = side == 0 ? Side::Left : Side::Right;
    for (std::size_t c = 0; c < m_columns.size(); ++c)
        if (wanted[c] && m_columns[c].key.side == key && isLegGesture(m_columns[c].key))
            return true;
    return false;
}

// A free foot that a gesture or the weight took lower than the source foot was at this frame,
// and into the band of contact height over the floor (or under the floor), is lifted back out of
// it: first by raising the leg's edited columns within their sectors (their labels kept, no
// other column turned), then, for what is still missing, by solving the leg, the foot's rotation
// kept. So an edit of a free leg neither puts the foot through the floor nor makes it touch the
// floor where the source did not.
void Synthesizer::keepAboveFloor(int side, std::int64_t frame, const Wanted& wanted,
                                 const PerformerBasis& roomBasis) {
    const auto f = static_cast<std::size_t>(frame);
    const FootAim aim = m_weightPlan.aimAt(side, frame);
    if (aim.plant >= 0 && aim.weight == 1.0)
        return; // planted: at the floor by construction
    const SupportLeg& leg = m_weight->sampled.leg(side);
    const glm::dvec3& up = m_weight->room.up;
    // Not into the band where a foot reads as on the floor, unless the source foot was there.
    const double band =
        m_weight->measure.floor +
        kContactBand * m_in.sourceNotation->settings.supports.contactHeight * m_weight->measure.leg;
    const double sourceLowest = m_weight->sampled.lowest[static_cast<std::size_t>(side)][f];
    // A foot the plan lifts clear of the floor (freed where the source stood, docs/supports.md
    // "Free feet") is at least that high: the lift is planned on the source foot's height, and a
    // gesture that takes the foot lower would otherwise leave it sliding along the floor.
    double floorAt = std::max(std::min(band, sourceLowest), sourceLowest + aim.lift);
    // Where no leg is solved this frame, the body's shift comes after (shiftBody): the pose has
    // it still to come. The foot rises with a jump's pelvis or a raised level then, and has only
    // the rest to make up now (bending the knee for all of it took a deleted step's leg out of
    // its held sector); it is carried by the body's travel then too.
    const glm::dvec3 pending = legsPlaced(frame) ? glm::dvec3(0.0) : m_weightPlan.shiftAt(frame);
    const glm::dvec3 carriedBy = aim.shift - pending;
    // A foot the capture rests on the floor (in contact, though the score has the leg free: the
    // weight on the other foot) that the edited leg carries away from where the capture's was
    // is lifted clear of the band too: it would be dragged along the floor.
    if (m_weight->measure.contact[static_cast<std::size_t>(side)][f] && legMoved(wanted, side) &&
        carriedDistance(side, frame, carriedBy) > skatingStep())
        floorAt = std::max(floorAt, liftedToward(side, frame, band));
    floorAt -= glm::dot(pending, up);
    double lowest = lowestFootPoint(side);
    // A foot the weight's plan places is solved anyway: raising a column would be undone.
    if (lowest < floorAt &&
        (m_weightPlan.follows(side, f) || m_weightPlan.onlyLifts(side, frame, up)))
        lowest = raiseLegColumns(side, frame, wanted, roomBasis, floorAt);
    // A foot that lands next frame away from where the gesture has it (its columns raised) would
    // sweep onto its spot along the floor: it waits over the spot instead, clear of the band, and
    // comes straight down.
    if (m_weightPlan.landsNext(side, frame) &&
        frame + 1 < static_cast<std::int64_t>(m_in.source->frameCount) &&
        carriedDistance(side, frame, carriedBy) > skatingStep() &&
        waitOverLanding(side, frame + 1, band, pending))
        return;
    const double deficit = floorAt - lowest;
    if (deficit <= 0.0)
        return;
    const glm::dvec3 target = m_position[static_cast<std::size_t>(leg.ankle)] + up * deficit;
    if (aim.plant >= 0 || aim.onFloor)
        solveLeg(side, target, glm::quat_cast(m_world[static_cast<std::size_t>(leg.ankle)]));
    else
        liftKeepingSectors(side, frame, target, floorAt, roomBasis);
}

// The leg solved for the ankle at `target`, the foot's rotation kept, and then its thigh and
// shin kept in the score's sectors where the foot's lowest point stays at `floorAt` or above.
void Synthesizer::liftKeepingSectors(int side, std::int64_t frame, const glm::dvec3& target,
                                     double floorAt, const PerformerBasis& roomBasis) {
    const SupportLeg& leg = m_weight->sampled.leg(side);
    const glm::dmat3 footRotation = m_world[static_cast<std::size_t>(leg.ankle)];
    solveLeg(side, target, glm::quat_cast(footRotation));
    // The solve turns the thigh and the shin, which the notator may then read in other sectors
    // than the score's (the Bandai walk's left shin given forward/high: the foot lifted at the
    // swing's end turned the thigh out of place/low). Put back in their sectors where the foot
    // still clears what it must: both first; where that takes the foot into the band, the thigh
    // alone (unless the shin was in its sector: the same turn), then the shin alone. Not a foot
    // easing onto the floor (keepAboveFloor solves that one only).
    const SectorsTurned both = keepLegSectors(side, frame, target, footRotation, roomBasis, {});
    if (!both.turned() || lowestFootPoint(side) >= floorAt)
        return;
    solveLeg(side, target, glm::quat_cast(footRotation));
    for (const SectorsTurned only : {SectorsTurned{.thigh = true}, SectorsTurned{.shin = true}}) {
        if ((only.thigh && !(both.thigh && both.shin)) || (only.shin && !both.thigh))
            continue; // what `both` already did
        if (!keepLegSectors(side, frame, target, footRotation, roomBasis, only).turned())
            continue;
        if (lowestFootPoint(side) >= floorAt)
            return;
        solveLeg(side, target, glm::quat_cast(footRotation));
    }
}

// What the notator is to read in column c at `frame`: the planned piece's value, or the source's
// label where the piece copies the source.
SymbolValue Synthesizer::readsAt(const Column& column, std::int64_t frame) const {
    const auto& pieces = column.plan.pieces;
    auto it = std::upper_bound(pieces.begin(), pieces.end(), frame,
                               [](std::int64_t f, const PlanPiece& p) { return f < p.end; });
    if (it == pieces.end() || it->kind == PlanPiece::Kind::Source)
        return column.source.label[static_cast<std::size_t>(frame)];
    return it->value;
}

// After the leg was solved to lift the foot: a thigh or shin the solve took out of the sector
// the score has there is turned back into it, the thigh first, the shin then aimed at the
// solve's ankle again; the foot keeps its rotation.
Synthesizer::SectorsTurned Synthesizer::keepLegSectors(int side, std::int64_t frame,
                                                       const glm::dvec3& ankleAim,
                                                       const glm::dmat3& footRotation,
                                                       const PerformerBasis& roomBasis,
                                                       SectorsTurned only) {
    const SupportLeg& leg = m_weight->sampled.leg(side);
    const Side key = side == 0 ? Side::Left : Side::Right;
    const NotationSettings& settings = m_in.sourceNotation->settings;
    SectorsTurned turned;
    for (const Column& column : m_columns) {
        if (column.key.side != key ||
            (column.key.part != BodyPart::Thigh && column.key.part != BodyPart::LowerLeg))
            continue;
        const PerformerBasis basis = basisFor(column, roomBasis);
        const bool thigh = column.key.part == BodyPart::Thigh;
        if (turned.thigh && !thigh) {
            const glm::dvec3 toAnkle = ankleAim - m_position[static_cast<std::size_t>(leg.knee)];
            if (glm::length(toAnkle) > 1e-12)
                turnToward(column, glm::normalize(toAnkle));
        }
        const glm::dvec3 segment = m_position[static_cast<std::size_t>(column.distal)] -
                                   m_position[static_cast<std::size_t>(column.proximal)];
        if (glm::length(segment) < 1e-12)
            continue;
        const glm::dvec3 d = glm::normalize(basis.toPerformer(segment));
        const SymbolValue value = readsAt(column, frame);
        if (m_classify.plain({d.x, d.y, d.z}, 1.0) == value)
            continue;
        if (only.turned() && !(thigh ? only.thigh : only.shin))
            continue;
        // Only as far as the label needs (within the hysteresis of the sector's boundary, a
        // fortieth of the way to its centre at a time): the frames around were not solved, and
        // a turn well into the sector made the leg jump there for this frame alone.
        turnToward(column, glm::normalize(basis.toWorld(
                               intoSectorBy(d, column.key, value, *column.plan.conversion, settings,
                                            -(settings.hysteresisDegrees - 1.0), 40))));
        (thigh ? turned.thigh : turned.shin) = true;
    }
    if (turned.turned())
        turnJoint(leg.ankle,
                  footRotation * glm::transpose(m_world[static_cast<std::size_t>(leg.ankle)]));
    return turned;
}

// How high a foot the edited leg carries away from where the capture rests it is lifted at
// `frame`: to `band`, but over a thirtieth of a second from the first frame it is carried (so
// fast a foot reads as off the floor): lifted there at once, a push-off's foot jumped up in one
// frame at 120 fps (38 leg/s).
double Synthesizer::liftedToward(int side, std::int64_t frame, double band) const {
    const auto frames =
        std::max<std::int64_t>(1, std::llround(1.0 / (30.0 * m_in.source->frameTime)));
    const std::vector<char>& contact = m_weight->measure.contact[static_cast<std::size_t>(side)];
    const Side key = side == 0 ? Side::Left : Side::Right;
    std::int64_t since = 0;
    for (; since + 1 < frames && frame - since - 1 >= 0; ++since) {
        const std::int64_t g = frame - since - 1;
        // Carried then too: a column turned from the capture's (a blend's first frames, still on
        // the capture's direction, carry nothing; counted, they lifted the foot all the way in
        // the first frame that did, the PyMO walk's left thigh at frame 530).
        const bool moved = std::ranges::any_of(m_columns, [&](const Column& c) {
            if (c.key.side != key || !isLegGesture(c.key))
                return false;
            const std::optional<glm::dvec3> w = c.plan.wanted(g, c.source);
            return w && glm::dot(*w, c.source.performerDirection[static_cast<std::size_t>(g)]) <
                            std::cos(kCarryingDegrees / kDegrees);
        });
        if (!moved || !contact[static_cast<std::size_t>(g)])
            break;
    }
    const double sourceLowest =
        m_weight->sampled.lowest[static_cast<std::size_t>(side)][static_cast<std::size_t>(frame)];
    const double share = static_cast<double>(since + 1) / static_cast<double>(frames);
    return sourceLowest + (band - sourceLowest) * std::min(1.0, share);
}

// The leg solved for the foot as it will stand at `landing` (the capture's foot with the plan's
// shift, or its plant), raised until its lowest point is at `band`; `pending` is the body's
// shift this frame's pose does not have yet. False, and nothing solved, where the foot is over
// its spot already.
bool Synthesizer::waitOverLanding(int side, std::int64_t landing, double band,
                                  const glm::dvec3& pending) {
    const auto l = static_cast<std::size_t>(landing);
    const glm::dvec3& up = m_weight->room.up;
    const FootAim next = m_weightPlan.aimAt(side, landing);
    const FootTrack& track = m_weight->feet[static_cast<std::size_t>(side)];
    glm::dvec3 ankle = glm::dvec3(track.ankle[l]) + next.shift;
    glm::dquat rotation = glm::dquat(track.rotation[l]);
    double lowest =
        m_weight->sampled.lowest[static_cast<std::size_t>(side)][l] + glm::dot(next.shift, up);
    if (next.plant >= 0) {
        const Plant plant = m_weightPlan.plantAt(next.plant, landing);
        lowest += glm::dot(plant.ankle - ankle, up);
        ankle = plant.ankle;
        rotation = plant.rotation;
    }
    // Already over the spot (within a frame's travel at the skating speed): it comes down from
    // where it is; raised to the band for this frame alone, the leg jumped up and down again.
    const glm::dvec3 away =
        m_position[static_cast<std::size_t>(m_weight->sampled.leg(side).ankle)] - (ankle - pending);
    if (glm::length(away - up * glm::dot(away, up)) <= skatingStep())
        return false;
    solveLeg(side, ankle - pending + up * std::max(0.0, band - lowest), rotation);
    return true;
}

// How far the foot is, horizontally, from where the source foot was at this frame as the
// weight's plan moves it (`shift`): the farther of the ankle's and the tip's distances.
double Synthesizer::carriedDistance(int side, std::int64_t frame, const glm::dvec3& shift) const {
    const auto f = static_cast<std::size_t>(frame);
    const SupportLeg& leg = m_weight->sampled.leg(side);
    const FootTrack& track = m_weight->feet[static_cast<std::size_t>(side)];
    const glm::dvec3& up = m_weight->room.up;
    auto flat = [&](const glm::dvec3& d) { return glm::length(d - up * glm::dot(d, up)); };
    const glm::dvec3 ankle = m_position[static_cast<std::size_t>(leg.ankle)];
    glm::dvec3 tip = m_position[static_cast<std::size_t>(leg.toe)];
    for (int n : leg.footPoints)
        if (glm::length(m_position[static_cast<std::size_t>(n)] - ankle) > glm::length(tip - ankle))
            tip = m_position[static_cast<std::size_t>(n)];
    return std::max(flat(ankle - glm::dvec3(track.ankle[f]) - shift),
                    flat(tip - glm::dvec3(track.toe[f]) - shift));
}

// How far a foot moves in one frame at the speed that reads as skating (0.5 leg/s).
double Synthesizer::skatingStep() const {
    return 0.5 * m_in.sourceNotation->source.frameTime * m_weight->measure.leg;
}

double Synthesizer::lowestFootPoint(int side) const {
    const glm::dvec3& up = m_weight->room.up;
    double lowest = 1e300;
    for (int n : m_weight->sampled.leg(side).footPoints)
        lowest = std::min(lowest, glm::dot(m_position[static_cast<std::size_t>(n)], up));
    return lowest;
}

// From the foot up, each edited column of the leg is raised by the least angle that brings the
// foot's lowest point to `floorAt` (bisection), or as far as its sector allows; the columns below
// it are pointed again (an unedited one keeps its source direction). Then, for what is still
// missing, the foot's own column the same way if the edit left it the source's, from its source
// direction where that lies well inside the source's label: the notator reads it as before,
// where solving the leg for it would turn the thigh and the shin (raising those two unedited
// columns as well was tried: fewer edits notated back). Returns the lowest point's height.
double Synthesizer::raiseLegColumns(int side, std::int64_t frame, const Wanted& wanted,
                                    const PerformerBasis& roomBasis, double floorAt) {
    const auto f = static_cast<std::size_t>(frame);
    const Side key = side == 0 ? Side::Left : Side::Right;
    const NotationSettings& settings = m_in.sourceNotation->settings;
    const double margin = settings.hysteresisDegrees + 2.0;
    auto ofLeg = [&](std::size_t c) {
        return m_columns[c].key.side == key && isLegGesture(m_columns[c].key);
    };
    auto raisable = [&](std::size_t c, bool edited) -> std::optional<glm::dvec3> {
        if (!ofLeg(c) || wanted[c].has_value() != edited)
            return std::nullopt;
        if (edited)
            return wanted[c];
        const ColumnSource& source = m_columns[c].source;
        if (m_columns[c].key.part != BodyPart::Foot ||
            !wellInside(source.performerDirection[f], source.label[f], settings, margin))
            return std::nullopt;
        return source.performerDirection[f];
    };
    Wanted pointed = wanted;
    double lowest = lowestFootPoint(side);
    for (bool edited : {true, false})
        for (std::size_t c = m_columns.size(); c-- > 0 && lowest < floorAt;) {
            const std::optional<glm::dvec3> from = raisable(c, edited);
            const double room = from ? raiseRoom(*from, settings, margin) : 0.0;
            if (room <= 0.0)
                continue;
            auto raiseBy = [&](double degrees) {
                pointed[c] = raised(*from, degrees);
                pointColumn(c, pointed[c], frame, roomBasis);
                for (std::size_t below = c + 1; below < m_columns.size(); ++below)
                    if (ofLeg(below))
                        pointColumn(below, pointed[below], frame, roomBasis);
                return lowestFootPoint(side);
            };
            double low = 0.0, high = room;
            if (raiseBy(high) >= floorAt)
                for (int step = 0; step < 12; ++step) {
                    const double middle = (low + high) / 2;
                    (raiseBy(middle) >= floorAt ? high : low) = middle;
                }
            lowest = raiseBy(high);
        }
    return lowest;
}

// Two-bone inverse kinematics: the knee stays in the plane it bends in (continuous with the
// frames that follow the source), the ankle reaches its aim, the foot takes its rotation.
void Synthesizer::placeFoot(int side, std::int64_t frame) {
    const SupportLeg& leg = m_weight->sampled.leg(side);
    const FootAim aim = m_weightPlan.aimAt(side, frame);
    auto pos = [&](int n) { return m_position[static_cast<std::size_t>(n)]; };
    glm::dvec3 target = pos(leg.ankle) - m_weightPlan.shiftAt(frame) + aim.shift;
    glm::dquat rotation = glm::quat_cast(m_world[static_cast<std::size_t>(leg.ankle)]);
    if (aim.plant >= 0) {
        const Plant plant = m_weightPlan.plantAt(aim.plant, frame);
        // Near a plant the foot eases into (or out of) it: at rest when it touches down.
        target = aim.weight == 1.0 ? plant.ankle : target + (plant.ankle - target) * aim.weight;
        rotation = glm::slerp(rotation, plant.rotation, aim.weight);
    }
    solveLeg(side, target, rotation);
    if (aim.plant >= 0)
        holdToes(side, m_weightPlan.plants[static_cast<std::size_t>(aim.plant)].poseFrame,
                 aim.weight);
}

void Synthesizer::holdToes(int side, std::int64_t poseFrame, double weight) {
    const std::vector<int>& toes = m_toes[static_cast<std::size_t>(side)];
    if (toes.empty() || weight <= 0.0)
        return;
    if (poseFrame != m_poseFrame) {
        const std::size_t stride = m_in.skeleton->channelCount;
        localTransforms(
            *m_in.skeleton,
            {m_in.source->frames.data() + static_cast<std::size_t>(poseFrame) * stride, stride},
            m_poseLocal, m_poseTranslation);
        m_poseFrame = poseFrame;
    }
    for (int n : toes) {
        const auto i = static_cast<std::size_t>(n);
        m_local[i] = weight >= 1.0
                         ? m_poseLocal[i]
                         : glm::mat3_cast(glm::slerp(glm::quat_cast(m_local[i]),
                                                     glm::quat_cast(m_poseLocal[i]), weight));
        m_modified[i] = 1;
    }
    solveFrom(toes.front());
}

void Synthesizer::solveLeg(int side, const glm::dvec3& target, const glm::dquat& rotation) {
    const SupportLeg& leg = m_weight->sampled.leg(side);
    auto pos = [&](int n) { return m_position[static_cast<std::size_t>(n)]; };
    const glm::dvec3 hip = pos(leg.hip), knee = pos(leg.knee);
    const glm::dvec3 bent = kneeFor(hip, glm::length(knee - hip),
                                    glm::length(pos(leg.ankle) - knee), target, knee - hip);
    if (glm::length(bent - hip) > 1e-12 && glm::length(knee - hip) > 1e-12)
        turnJoint(leg.hip, rotationBetween(knee - hip, bent - hip));
    const glm::dvec3 shin = pos(leg.ankle) - pos(leg.knee);
    if (glm::length(shin) > 1e-12 && glm::length(target - pos(leg.knee)) > 1e-12)
        turnJoint(leg.knee, rotationBetween(shin, target - pos(leg.knee)));
    turnJoint(leg.ankle, glm::mat3_cast(rotation) *
                             glm::transpose(m_world[static_cast<std::size_t>(leg.ankle)]));
}

} // namespace kg::core

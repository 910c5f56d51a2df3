#pragma once
// The synthesizer (the backward translation, docs/rules.md section 7): an edited score and its
// source become channel frames. Unchanged symbols copy the source bit for bit; changed and
// inserted ones follow the conversion template (keeping some of the source's own movement);
// gaps hold the last direction reached; blends across boundaries keep velocity continuous.
// Other columns keep their source world direction; unmapped joints their local rotations.

#include "bvh/skeleton.h"
#include "kinematics/forwardkinematics.h"
#include "notate/performerframe.h"
#include "notate/sectors.h"
#include "notation/score.h"
#include "synthesis/conversiontemplate.h"
#include "synthesis/synthesisplan.h"
#include "synthesis/weightplan.h"
#include "synthesis/weightsource.h"

#include <array>
#include <memory>

namespace kg::core {

struct SynthesisInput {
    const Clip* source = nullptr;
    const Skeleton* skeleton = nullptr;    // compiled from *source
    const Score* sourceNotation = nullptr; // the source notated (the reference for "unchanged")
    const ConversionTemplate* conversion = nullptr;
};

class Synthesizer {
public:
    // Checks the input (ErrorCode::Invalid naming what is wrong) and prepares the source's
    // directions; the inputs must outlive the synthesizer.
    static Result<std::unique_ptr<Synthesizer>> create(const SynthesisInput& input);
    ~Synthesizer();

    // Synthesizes the whole clip from `edited` (same columns and settings as the source notation).
    Status synthesize(const Score& edited);
    // After an edit of `column` that changed ticks [begin, end): recomputes that column's plan
    // (for a support column, the weight's plan and the plans of the leg gesture columns of its
    // side) and only the frames it can reach (the span, its blends, a gap after it; for a
    // support column the frames whose weight changed). After an edit of several columns, update
    // the support columns first: the legs' own updates then solve with every plan final.
    Status update(const Score& edited, const ColumnKey& column, std::int64_t begin,
                  std::int64_t end);
    // Drops the blends kept from earlier plans, so that the next call chooses every blend anew
    // (the result is the same; tests use it to check that).
    void forgetBlends();

    // The synthesized channel frames, the source's layout.
    const std::vector<double>& frames() const { return m_frames; }
    // The frames the last synthesize() or update() computed rather than copied, as ranges.
    const std::vector<std::pair<std::int64_t, std::int64_t>>& touched() const { return m_touched; }
    // The frame after those the weight's plan covers (0 where the supports are the source's).
    std::int64_t plannedUntil() const { return m_weightPlan.windowEnd(); }
    // The synthesized clip: the source with these frames.
    Clip clip() const;

private:
    struct Column;
    using Wanted = std::vector<std::optional<glm::dvec3>>; // per column, the plan's direction
    explicit Synthesizer(const SynthesisInput& input);
    Status prepare();
    Column columnFor(const ResolvedMapping::Segment& segment,
                     const std::vector<Symbol>& notated) const;
    Status measureSource(); // the source's directions and labels, every column and frame
    // The column's plan for `edited` after a change of ticks [begin, end); the frames
    // [first, end) that may now differ.
    std::pair<std::int64_t, std::int64_t> replan(Column& column, const Score& edited,
                                                 std::int64_t begin, std::int64_t end);
    void solveRange(std::int64_t first, std::int64_t end);
    void solveFrame(std::int64_t frame);
    void writeChannels(std::int64_t frame); // the modified joints' rotation channels
    // The weight (docs/synthesis.md "Planted feet"): a new plan for `edited`, and the frames
    // [first, end) outside which it changed only the body's offset.
    std::vector<std::pair<std::int64_t, std::int64_t>> replanWeight(const Score& edited);
    void shiftBody(std::int64_t frame); // the mover's position channels, source + shift
    // The mover's rotation channels in `out` turned by `turn`; returns its position's change.
    glm::dvec3 turnMover(const BodyTurn& turn, const glm::dvec3& shift, const double* row,
                         double* out) const;
    void placeFeet(std::int64_t frame); // after the gestures: the body moved, the legs solved
    void placeFoot(int side, std::int64_t frame);
    void liftKeepingSectors(int side, std::int64_t frame, const glm::dvec3& target, double floorAt,
                            const PerformerBasis& roomBasis);
    SymbolValue readsAt(const Column& column, std::int64_t frame) const;
    // Which of a leg's thigh and shin were turned back into their sectors (as an argument:
    // which may be; none set, both).
    struct SectorsTurned {
        bool thigh = false, shin = false;
        bool turned() const { return thigh || shin; }
    };
    SectorsTurned keepLegSectors(int side, std::int64_t frame, const glm::dvec3& ankleAim,
                                 const glm::dmat3& footRotation, const PerformerBasis& roomBasis,
                                 SectorsTurned only);
    bool legMoved(const Wanted& wanted, int side) const;
    // Column c pointed as the plan wants at this frame, or kept at its source direction where a
    // joint above it was turned.
    void pointColumn(std::size_t c, const std::optional<glm::dvec3>& wanted, std::int64_t frame,
                     const PerformerBasis& roomBasis);
    bool ancestorModified(int node) const;
    void keepAboveFloor(int side, std::int64_t frame, const Wanted& wanted,
                        const PerformerBasis& roomBasis);
    // The leg's edited gesture columns, then its unedited foot column, raised within their
    // sectors toward the foot's lowest point being at `floorAt` (synthesizerfeet.cpp); returns
    // the lowest point's height.
    double liftedToward(int side, std::int64_t frame, double band) const;
    double raiseLegColumns(int side, std::int64_t frame, const Wanted& wanted,
                           const PerformerBasis& roomBasis, double floorAt);
    double lowestFootPoint(int side) const;
    bool legsPlaced(std::int64_t frame) const;
    double carriedDistance(int side, std::int64_t frame, const glm::dvec3& shift) const;
    double skatingStep() const;
    bool waitOverLanding(int side, std::int64_t landing, double band, const glm::dvec3& pending);
    // The leg's hip and knee turned so that the ankle reaches `target`, the foot given `rotation`.
    void solveLeg(int side, const glm::dvec3& target, const glm::dquat& rotation);
    // The joints below the ankle turned `weight` of the way to their rotations at `poseFrame`
    // (a planted foot's toes stay as in its pose: bent at push-off they would go into the floor).
    void holdToes(int side, std::int64_t poseFrame, double weight);
    // The frame `column` is measured in, for the pose in m_position.
    PerformerBasis basisFor(const Column& column, const PerformerBasis& roomBasis) const;
    void solveFrom(int node); // world transforms of node and all after it
    void turnJoint(int joint, const glm::dmat3& worldTurn);
    void turnToward(const Column& column, const glm::dvec3& target);

    SynthesisInput m_in;
    SectorClassifier m_classify;        // the source notation's sectors, for what a pose reads as
    std::vector<Column> m_columns;      // in the order their first driver appears (parents first)
    std::optional<TorsoJoints> m_torso; // set when directions are measured in the torso frame
    std::vector<double> m_frames;
    std::vector<std::pair<std::int64_t, std::int64_t>> m_touched;
    std::optional<WeightSource> m_weight; // none: the feet are not planted (docs/synthesis.md)
    WeightPlan m_weightPlan;
    bool m_moverTurned = false; // a plan since the last whole synthesis turned the body somewhere
    // Per-frame workspace.
    std::vector<glm::dmat3> m_local, m_world;
    std::vector<glm::dvec3> m_translation, m_position;
    std::vector<char> m_modified;
    std::array<std::vector<int>, 2> m_toes; // per foot: the joints below the ankle, in order
    std::vector<glm::dmat3> m_poseLocal;    // the local rotations at m_poseFrame
    std::vector<glm::dvec3> m_poseTranslation;
    std::int64_t m_poseFrame = -1;
    LocalToWorldJob m_toWorld; // over the workspace above, validated once
};

} // namespace kg::core

#pragma once
// The blends a column's plan has chosen, kept between plans. Choosing a blend runs the notator's
// classifier over up to 160 candidates; a plan is rebuilt whole after each edit (a drag step),
// so without this every edited boundary of the column would be searched again at every step.
// A blend's choice depends only on the pieces and symbols around its boundary, so it is kept
// with all of those and reused when they are all equal: the plan is the same as a fresh one.

#include "synthesis/synthesisplan.h"

#include <unordered_map>
#include <vector>

namespace kg::core {

struct BlendContext;

// Where a blend reaches and how it is shaped: what chooseBlend writes into a piece.
struct ChosenBlend {
    std::int64_t blendFirst = 0;
    std::int64_t blendEnd = 0;
    double blendMiddle = 0.5;
    int blendSharpness = 1;
    bool viaCentre = false;
    glm::dvec3 centre{0, 0, 1};

    friend bool operator==(const ChosenBlend&, const ChosenBlend&) = default;
};

ChosenBlend chosenBlend(const PlanPiece& piece);
void applyBlend(PlanPiece& piece, const ChosenBlend& blend);

class BlendMemo {
public:
    // The blend kept for the boundary into plan.pieces[after], when everything its choice
    // depended on is as it was; else null, and keepFound() keeps the one then chosen.
    const ChosenBlend* find(const ColumnPlan& plan, std::size_t after, const BlendContext& c);
    void keepFound(const ChosenBlend& blend);
    void clear() { m_entries.clear(); }
    // Around the building of one plan: afterwards only the blends that plan has are kept.
    void beginPlan() { ++m_plan; }
    void endPlan();

private:
    struct Entry {
        std::vector<double> inputs;
        ChosenBlend blend;
        std::uint64_t plan = 0; // the last plan that had it
    };
    std::unordered_map<std::int64_t, Entry> m_entries; // by the boundary's first frame
    std::uint64_t m_plan = 0;                          // counts the plans built
    std::int64_t m_lookedUp = 0;                       // the last find()'s boundary
    std::vector<double> m_inputs;                      // and its inputs
};

} // namespace kg::core

#pragma once
// The synthesizer's view of one column (private to synthesizer.cpp and synthesizerfeet.cpp):
// the segment it points, the source's directions and the plan of the edited score.

#include "synthesis/blendmemo.h"
#include "synthesis/synthesizer.h"

namespace kg::core {

struct Synthesizer::Column {
    ColumnKey key;
    int proximal = -1;
    int distal = -1;
    std::vector<int> drivers; // joints turned to point the segment, root side first
    ColumnSource source;      // the source's directions in the performer frame
    ColumnPlan plan;
    BlendMemo blends; // the blends of earlier plans, reused where nothing around them changed
    const std::vector<Symbol>* sourceSymbols = nullptr;
};

} // namespace kg::core

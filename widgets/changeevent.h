#pragma once
// What changed in the open documents: the one notification the views listen to (as Tiled's
// ChangeEvent). MotionDocument and ScoreDocument each emit changed(const ChangeEvent&).

#include "notation/columns.h"

#include <cstdint>

namespace kg::widgets {

struct ChangeEvent {
    enum class What {
        Clip,   // a new clip (or the same read with another position rule): everything anew
        Score,  // a new score (notated, read or recovered) or none
        Edit,   // an edit, undo or redo changed `column` between ticks [begin, end)
        Motion, // the synthesized motion changed (after Score, or after the Edit events of one
                // step)
    };
    What what = What::Clip;
    core::ColumnKey column; // Edit only
    std::int64_t begin = 0; // Edit only: ticks
    std::int64_t end = 0;
};

} // namespace kg::widgets

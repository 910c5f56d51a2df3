#include "notation/supportedits.h"

#include "notation/supportspans.h"

#include <algorithm>
#include <cstdio>

namespace kg::core {
namespace {

Error refuse(const std::string& message) {
    return Error{.code = ErrorCode::Invalid, .message = message};
}

std::string beatText(std::int64_t tick) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(tick) / kTicksPerBeat);
    return text;
}

std::string legName(Side side) {
    return side == Side::Left ? "left" : "right";
}

// Where the symbol `edit` writes will lie once it is applied; nullopt for a delete or an edit
// of a symbol that does not exist (applyEdit names that).
std::optional<TickSpan> writtenSpan(const Score& score, const Edit& edit) {
    auto existing = [&](const ColumnKey& key, std::uint64_t id) -> const Symbol* {
        const ScoreColumn* column = score.column(key);
        return column ? findSymbol(*column, id) : nullptr;
    };
    if (const auto* e = std::get_if<InsertEdit>(&edit))
        return TickSpan{e->symbol.start, e->symbol.end()};
    if (const auto* e = std::get_if<ResizeEdit>(&edit))
        return TickSpan{e->start, e->start + e->duration};
    if (const auto* e = std::get_if<MoveEdit>(&edit))
        if (const Symbol* s = existing(e->column, e->id))
            return TickSpan{s->start + e->delta, s->end() + e->delta};
    if (const auto* e = std::get_if<SetValueEdit>(&edit))
        if (const Symbol* s = existing(e->column, e->id))
            return TickSpan{s->start, s->end()};
    return std::nullopt;
}

// The edits that clear [span) of `column` (of the symbols of sign `only`, if given): symbols
// inside deleted, those across an edge shortened, one across both split in two.
void clearSpan(const ScoreColumn& column, const TickSpan& span, std::vector<Edit>& out,
               std::optional<Sign> only = std::nullopt) {
    for (const Symbol& s : column.symbols) {
        if (s.end() <= span.begin || s.start >= span.end || (only && s.value.sign != *only))
            continue;
        const bool before = s.start<span.begin, after = s.end()> span.end;
        if (!before && !after) {
            out.push_back(DeleteEdit{column.key, s.id});
            continue;
        }
        if (before)
            out.push_back(ResizeEdit{column.key, s.id, s.start, span.begin - s.start});
        else
            out.push_back(ResizeEdit{column.key, s.id, span.end, s.end() - span.end});
        if (before && after)
            out.push_back(
                InsertEdit{column.key, {0, span.end, s.end() - span.end, s.value, std::nullopt}});
    }
}

// A gesture of a leg written over `span`: that leg's supports there go; the other foot must be
// on the floor throughout, and no turn on both feet may stand there.
Status freeLeg(const Score& score, Side side, const TickSpan& span, std::vector<Edit>& out) {
    if (!coversAny(supportedSpans(score, side), span.begin, span.end))
        return Done{};
    const std::string when = "from beat " + beatText(span.begin) + " to " + beatText(span.end);
    const Side other = side == Side::Left ? Side::Right : Side::Left;
    if (!coversAll(supportedSpans(score, other), span.begin, span.end))
        return refuse("a gesture of the " + legName(side) + " leg " + when + " frees it, but the " +
                      legName(other) +
                      " foot is not on the floor all that time: nothing would carry the weight "
                      "(write a step or a hold for the " +
                      legName(other) + " foot first)");
    const ScoreColumn* both = score.column({Side::Centre, BodyPart::Support});
    for (const Symbol& s : both ? both->symbols : std::vector<Symbol>{})
        if (s.start < span.end && span.begin < s.end() && onTheFeet(score, s))
            return refuse("a gesture of the " + legName(side) + " leg " + when +
                          " would free it during a turn on both feet (beat " + beatText(s.start) +
                          "): change the turn first");
    clearSpan(*score.column({side, BodyPart::Support}), span, out);
    return Done{};
}

// The symbol `edit` changes; 0 for an insert.
std::uint64_t editedId(const Edit& edit) {
    return std::visit(
        [](const auto& e) -> std::uint64_t {
            if constexpr (requires { e.id; })
                return e.id;
            else
                return 0;
        },
        edit);
}

// The value the symbol `edit` writes will have; nullopt as writtenSpan.
std::optional<SymbolValue> writtenValue(const Score& score, const Edit& edit) {
    if (const auto* e = std::get_if<InsertEdit>(&edit))
        return e->symbol.value;
    if (const auto* e = std::get_if<SetValueEdit>(&edit))
        return e->value;
    const ScoreColumn* column =
        score.column(std::visit([](const auto& e) { return e.column; }, edit));
    const std::uint64_t id = editedId(edit);
    const Symbol* symbol = column ? findSymbol(*column, id) : nullptr;
    return symbol ? std::optional(symbol->value) : std::nullopt;
}

// A step lasts until the next touch-down of either foot (docs/supports.md section 2), so a step
// of one foot that lasts past the other foot's next step, or that lands inside the other foot's
// step, could not be notated back as written: refused, saying where it must end.
Status checkStepsEndAtTouchDowns(const Score& score, Side side, const TickSpan& span) {
    const Side other = side == Side::Left ? Side::Right : Side::Left;
    const ScoreColumn* column = score.column({other, BodyPart::Support});
    for (const Symbol& s : column ? column->symbols : std::vector<Symbol>{}) {
        if (!s.value.isDirection())
            continue;
        const std::string step = "a step of the " + legName(side) + " foot from beat " +
                                 beatText(span.begin) + " to " + beatText(span.end);
        if (span.begin < s.start && s.start < span.end)
            return refuse(step + " would last past the " + legName(other) +
                          " foot's step at beat " + beatText(s.start) +
                          ": a step ends where the other foot steps (end it at beat " +
                          beatText(s.start) + ")");
        if (s.start < span.begin && span.begin < s.end())
            return refuse(step + " would land inside the " + legName(other) +
                          " foot's step from beat " + beatText(s.start) + " to " +
                          beatText(s.end()) + ", which would then end at beat " +
                          beatText(span.begin) + " (shorten that step first)");
    }
    return Done{};
}

// The other foot's steps in `score` (its support column's direction symbols), in order.
std::vector<const Symbol*> otherFootSteps(const Score& score, Side side) {
    std::vector<const Symbol*> out;
    const ScoreColumn* column =
        score.column({side == Side::Left ? Side::Right : Side::Left, BodyPart::Support});
    if (!column)
        return out;
    for (const Symbol& s : column->symbols) // (not `column ? ... : {}`: that would copy them)
        if (s.value.isDirection())
            out.push_back(&s);
    return out;
}

// The edit of `edit` that moves a step's touch-down: its column, symbol, new start and the end
// the edit gives; nullopt for any other edit.
struct TouchDownMove {
    ColumnKey column;
    std::uint64_t id = 0;
    std::int64_t start = 0, end = 0;
    bool moved = false;
};
std::optional<TouchDownMove> touchDownMove(const Score& score, const Edit& edit) {
    const auto* move = std::get_if<MoveEdit>(&edit);
    const auto* resize = std::get_if<ResizeEdit>(&edit);
    if (!move && !resize)
        return std::nullopt;
    const ColumnKey key = move ? move->column : resize->column;
    const ScoreColumn* column = score.column(key);
    const Symbol* step = column ? findSymbol(*column, move ? move->id : resize->id) : nullptr;
    if (!step || (!move && resize->start == step->start))
        return std::nullopt;
    if (move)
        return TouchDownMove{key, step->id, step->start + move->delta, step->end() + move->delta,
                             true};
    return TouchDownMove{key, step->id, resize->start, resize->start + resize->duration, false};
}

// Across both support columns the notation writes turns alone (docs/supports.md section 2): two
// feet that land together are a step in each foot's column, and each foot holds in its own.
// A step or hold written across both could not be notated back: refused, saying what to write.
Status checkAcrossBoth(const ColumnKey& key, const std::optional<SymbolValue>& value,
                       const TickSpan& span) {
    if (key.side != Side::Centre || !value || value->sign == Sign::Turn)
        return Done{};
    const std::string what = value->isDirection() ? "a step" : "a hold";
    return refuse(what + " across both feet from beat " + beatText(span.begin) + " to " +
                  beatText(span.end) +
                  " cannot be written: across both support columns only a "
                  "turn on both feet is; write " +
                  what + " in each foot's column instead");
}

// A hold never stands where a turn on both feet does (docs/supports.md section 2, from the
// spec's rule for holds): a hold of one foot written where such a turn stands is refused,
// saying so (the turn is not cut under it); a turn on both feet written over the feet's holds
// cuts them there. Steps may go on under a turn on both feet, as the notator writes them.
Status checkHoldsBesideTurnOnBoth(const Score& score, const ColumnKey& key,
                                  const std::optional<SymbolValue>& value, const TickSpan& span,
                                  std::vector<Edit>& out) {
    if (!value)
        return Done{};
    if (key.side != Side::Centre && value->sign == Sign::Hold) {
        const ScoreColumn* both = score.column({Side::Centre, BodyPart::Support});
        for (const Symbol& s :
             both ? symbolsOver(*both, span.begin, span.end) : std::span<const Symbol>{})
            if (s.value.sign == Sign::Turn)
                return refuse("a turn on both feet stands from beat " + beatText(s.start) + " to " +
                              beatText(s.end()) + ": the " + legName(key.side) +
                              " foot cannot hold inside it; move or shorten the turn first");
    }
    if (key.side == Side::Centre && value->sign == Sign::Turn)
        for (Side side : {Side::Left, Side::Right})
            if (const ScoreColumn* column = score.column({side, BodyPart::Support}))
                clearSpan(*column, span, out, Sign::Hold);
    return Done{};
}

// The other foot's step held longer (`longer`) over what follows it in its column: a turn on
// that foot there (the pivot after its push-off) starts at the step's new end instead, so the
// body still turns as it did: shortened where it lasts past that end, else moved on whole (less
// where the next symbol leaves less room); a hold there is cut. A turn with no room left
// refuses the edit, saying so, rather than being lost.
Status makeRoomAfterStep(const Score& score, const ResizeEdit& longer, std::vector<Edit>& out) {
    const ScoreColumn& column = *score.column(longer.column);
    const std::int64_t was = findSymbol(column, longer.id)->end();
    const std::int64_t until = longer.start + longer.duration;
    if (until <= was)
        return Done{};
    const std::vector<Symbol>& symbols = column.symbols;
    for (std::size_t i = 0; i < symbols.size(); ++i) {
        const Symbol& s = symbols[i];
        if (s.start < was || s.start >= until)
            continue;
        if (s.value.sign != Sign::Turn) { // cut, as the leg's gestures are
            if (s.end() <= until)
                out.push_back(DeleteEdit{column.key, s.id});
            else
                out.push_back(ResizeEdit{column.key, s.id, until, s.end() - until});
            continue;
        }
        // A turn that lasts past the step's new end keeps its end (and so the capture's turn,
        // turnplan.h); one the step now covers moves on whole.
        const std::int64_t limit = i + 1 < symbols.size() ? symbols[i + 1].start : score.endTick();
        const std::int64_t end =
            s.end() > until ? s.end() : std::min(s.end() + (until - was), limit);
        if (end <= until)
            return refuse("the " + legName(longer.column.side) + " foot's turn at beat " +
                          beatText(s.start) + " would have no room after its step, held to beat " +
                          beatText(until) + " (move or shorten the turn first)");
        out.push_back(ResizeEdit{column.key, s.id, until, end - until});
        for (const ScoreColumn& c : score.columns) // the leg carries weight there now
            if (isLegGesture(c.key) && c.key.side == longer.column.side)
                clearSpan(c, {until, end}, out);
    }
    return Done{};
}

} // namespace

Result<std::optional<StepRetiming>> retimeStep(const Score& score, const ColumnKey& key,
                                               std::uint64_t id, std::int64_t start,
                                               std::int64_t end, bool moved) {
    const ScoreColumn* column = score.column(key);
    const Symbol* step = column ? findSymbol(*column, id) : nullptr;
    if (key.part != BodyPart::Support || key.side == Side::Centre || !step ||
        !step->value.isDirection() || !hasSupportColumns(score) || start == step->start)
        return std::optional<StepRetiming>{};
    const std::int64_t was = step->start;
    const std::vector<const Symbol*> other = otherFootSteps(score, key.side);
    const ColumnKey otherKey{key.side == Side::Left ? Side::Right : Side::Left, BodyPart::Support};
    for (const Symbol* s : other)
        if (start > was ? (s->start > was && s->start <= start)
                        : (s->start >= start && s->start < was))
            return refuse("a step of the " + legName(key.side) + " foot moved from beat " +
                          beatText(was) + " to " + beatText(start) + " would pass the " +
                          legName(otherKey.side) + " foot's step at beat " + beatText(s->start) +
                          ": a touch-down cannot pass the other foot's");
    StepRetiming out{.end = end};
    for (const Symbol* s : other) {
        // It lands inside that step, or the weight was handed over where it landed before: that
        // step ends where it lands now (shortened, or held longer).
        if ((s->start < start && start < s->end()) || (start > was && s->end() == was))
            out.otherFoot.push_back(ResizeEdit{otherKey, s->id, s->start, start - s->start});
        // A moved step still ends at the touch-down it ended at, or at the first after it lands.
        if (moved && s->start == step->end())
            out.end = s->start;
        if (s->start > start && s->start < out.end)
            out.end = s->start;
    }
    if (out.end <= start)
        return refuse("a step of the " + legName(key.side) + " foot moved to beat " +
                      beatText(start) + " would have no time before the " + legName(otherKey.side) +
                      " foot's next step");
    return std::optional<StepRetiming>{std::move(out)};
}

// A step is read where its foot comes down (docs/supports.md section 2), so one written right
// after a hold, turn or step of its own column (the foot still on the floor) or at the very start
// (the starting position) would read as the weight staying: refused, saying what to write
// instead.
Status checkStepHasTouchDown(const Score& score, const ColumnKey& key, std::uint64_t id,
                             const TickSpan& span) {
    const std::string step =
        "a step of the " + legName(key.side) + " foot at beat " + beatText(span.begin);
    if (span.begin == 0)
        return refuse(step + " is the starting position: a step begins where the foot comes "
                             "down, so write a hold there, or the step where the foot lands");
    const ScoreColumn& column = *score.column(key);
    auto name = [](const Symbol& s) {
        return s.value.isDirection() ? "step" : (s.value.sign == Sign::Turn ? "turn" : "hold");
    };
    // A hold or turn given a step's value stands on a foot already down, whatever is before it.
    const Symbol* was = id ? findSymbol(column, id) : nullptr;
    const bool wasOnTheFloor = was && !was->value.isDirection() && was->start == span.begin;
    for (const Symbol& s : column.symbols)
        if (s.id != id && s.end() == span.begin)
            return refuse(step + " follows its " + name(s) +
                          " on the floor: the foot must come down for a step, so leave a gap "
                          "before it (the foot in the air) or " +
                          (wasOnTheFloor || !s.value.isDirection()
                               ? std::string("keep the ") + name(wasOnTheFloor ? *was : s)
                               : std::string("let the step before it go on")));
    return Done{};
}

Result<std::vector<Edit>> editsKeepingWeight(const Score& score, const Edit& requested) {
    const ColumnKey key = std::visit([](const auto& e) { return e.column; }, requested);
    std::vector<Edit> out;
    Edit edit = requested;
    bool retimed = false;
    if (const std::optional<TouchDownMove> m = touchDownMove(score, requested)) {
        Result<std::optional<StepRetiming>> retiming =
            retimeStep(score, m->column, m->id, m->start, m->end, m->moved);
        if (!retiming)
            return retiming.error();
        if (*retiming) {
            // The other foot's steps first; where one is held longer its leg carries weight
            // there: its gestures go, and a turn or hold of its column there gives way.
            for (const Edit& e : (*retiming)->otherFoot) {
                const auto& r = std::get<ResizeEdit>(e);
                for (const ScoreColumn& c : score.columns)
                    if (isLegGesture(c.key) && c.key.side == r.column.side)
                        clearSpan(c, {r.start, r.start + r.duration}, out);
                if (Status room = makeRoomAfterStep(score, r, out); !room)
                    return room.error();
                out.push_back(e);
            }
            edit = ResizeEdit{m->column, m->id, m->start, (*retiming)->end - m->start};
            retimed = true;
        }
    }
    const std::optional<TickSpan> span = writtenSpan(score, edit);
    if (span && span->end > span->begin && hasSupportColumns(score)) {
        if (isLegGesture(key)) {
            if (Status s = freeLeg(score, key.side, *span, out); !s)
                return s.error();
        } else if (key.part == BodyPart::Support) {
            const std::optional<SymbolValue> value = writtenValue(score, edit);
            if (Status s = checkAcrossBoth(key, value, *span); !s)
                return s.error();
            if (Status s = checkHoldsBesideTurnOnBoth(score, key, value, *span, out); !s)
                return s.error();
            // A retimed step ends at touch-downs by construction (retimeStep).
            if (key.side != Side::Centre && value && value->isDirection()) {
                if (Status s = checkStepHasTouchDown(score, key, editedId(edit), *span); !s)
                    return s.error();
                if (!retimed)
                    if (Status s = checkStepsEndAtTouchDowns(score, key.side, *span); !s)
                        return s.error();
            }
            // The leg (both, for a sign across both) now carries weight: its gestures there go.
            for (const ScoreColumn& column : score.columns)
                if (isLegGesture(column.key) &&
                    (key.side == Side::Centre || column.key.side == key.side))
                    clearSpan(column, *span, out);
        }
    }
    out.push_back(edit);
    return out;
}

Result<std::vector<Edit>> applyKeepingWeight(Score& score, const Edit& edit) {
    Result<std::vector<Edit>> edits = editsKeepingWeight(score, edit);
    if (!edits)
        return edits.error();
    std::vector<Edit> inverses;
    const std::uint64_t nextId = score.nextId;
    for (const Edit& e : *edits) {
        Result<Edit> inverse = applyEdit(score, e);
        if (!inverse) {
            for (auto it = inverses.rbegin(); it != inverses.rend(); ++it)
                (void)applyEdit(score, *it); // the inverse of an applied edit always applies
            score.nextId = nextId;
            return inverse.error();
        }
        inverses.push_back(std::move(inverse).value());
    }
    std::reverse(inverses.begin(), inverses.end());
    return inverses;
}

} // namespace kg::core

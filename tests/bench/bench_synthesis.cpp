// Synthesis: regeneration after one edit on a 10-minute 120 fps clip (median and 99th
// percentile of the update call), and full synthesis in frames per second.

#include "benchfiles.h"

#include "bvh/bvhreader.h"
#include "bvh/skeleton.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "notation/columns.h"
#include "notation/scoreedit.h"
#include "notation/supportedits.h"
#include "synthesis/synthesizer.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <map>
#include <random>

using namespace kg;

namespace {

struct TenMinutes {
    core::Clip clip;
    core::Skeleton skeleton;
    core::JointMapping mapping;
    core::Score notation;
    std::unique_ptr<core::Synthesizer> synthesizer;
};

// Ten minutes at 120 fps of a shared file played forwards and backwards (so that it joins up),
// notated and ready to synthesize; made once per file.
TenMinutes& tenMinutesOf(const std::string& path) {
    static std::map<std::string, std::unique_ptr<TenMinutes>> made;
    std::unique_ptr<TenMinutes>& slot = made[path];
    if (slot)
        return *slot;
    slot = std::make_unique<TenMinutes>();
    TenMinutes& in = *slot;
    in.clip = core::readBvhFile(path).value();
    const std::size_t frames = 10 * 60 * 120, stride = in.clip.channelCount();
    std::vector<double> source = in.clip.frames;
    in.clip.frames.resize(frames * stride);
    for (std::size_t f = 0; f < frames; ++f)
        std::copy_n(source.data() + (f / in.clip.frameCount % 2
                                         ? in.clip.frameCount - 1 - f % in.clip.frameCount
                                         : f % in.clip.frameCount) *
                                        stride,
                    stride, in.clip.frames.data() + f * stride);
    in.clip.frameCount = frames;
    in.skeleton = core::compileSkeleton(in.clip).value();
    in.mapping = core::suggestMapping(in.clip).mapping;
    in.notation =
        core::NotatorJob{&in.clip,    &in.skeleton,
                         &in.mapping, core::NotationSettings::defaultsFor(in.clip.frameTime),
                         {},          {}}
            .run()
            .value();
    in.synthesizer = core::Synthesizer::create({&in.clip, &in.skeleton, &in.notation,
                                                &core::ConversionTemplate::standard()})
                         .value();
    return in;
}

TenMinutes& tenMinutes() {
    return tenMinutesOf(bench::ladderPath());
}
// The PyMO walk: a step every beat, both feet, for ten minutes.
TenMinutes& tenMinutesOfWalking() {
    return tenMinutesOf(bench::sharedBvhPath("pymo_av8walk_xyz_120fps.bvh"));
}

// One update call, its time appended to `micros` (microseconds).
void timedUpdate(core::Synthesizer& synthesizer, const core::Score& edited,
                 const core::ColumnKey& column, std::int64_t begin, std::int64_t end,
                 std::vector<double>& micros) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(synthesizer.update(edited, column, begin, end));
    micros.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
}

// The median and 99th percentile of the timed calls, in milliseconds.
void reportMillis(benchmark::State& state, std::vector<double>& micros) {
    std::sort(micros.begin(), micros.end());
    state.counters["median_ms"] = micros[micros.size() / 2] / 1000.0;
    state.counters["p99_ms"] =
        micros[std::min(micros.size() - 1, micros.size() * 99 / 100)] / 1000.0;
}

// One edit as the editor makes it: a symbol's value changed, then the update call.
void BM_RegenerateAfterOneEdit(benchmark::State& state) {
    TenMinutes& t = tenMinutes();
    (void)t.synthesizer->synthesize(t.notation);
    std::mt19937_64 random(7);
    std::vector<double> micros;
    for (auto _ : state) {
        state.PauseTiming();
        core::Score edited = t.notation;
        const core::ScoreColumn& column = edited.columns[random() % edited.columns.size()];
        const core::Symbol& s = column.symbols[random() % column.symbols.size()];
        const core::Edit edit =
            core::SetValueEdit{column.key, s.id, {core::Direction::Forward, core::Level::High}};
        const core::EditSpan span = core::editSpan(edited, edit);
        (void)core::applyEdit(edited, edit);
        state.ResumeTiming();
        timedUpdate(*t.synthesizer, edited, span.column, span.begin, span.end, micros);
        state.PauseTiming();
        (void)t.synthesizer->update(t.notation, span.column, span.begin,
                                    span.end); // back to the source
        state.ResumeTiming();
    }
    reportMillis(state, micros);
}

// One more edit in a column where every other symbol is already edited (a long editing
// session): the update call, as in the drag of the editor.
void BM_RegenerateInEditedColumn(benchmark::State& state) {
    TenMinutes& t = tenMinutes();
    core::Score busy = t.notation;
    core::ScoreColumn& column = *std::max_element(
        busy.columns.begin(), busy.columns.end(),
        [](const auto& a, const auto& b) { return a.symbols.size() < b.symbols.size(); });
    for (std::size_t i = 0; i < column.symbols.size(); i += 2)
        column.symbols[i].value = {core::Direction::Forward, core::Level::High};
    (void)t.synthesizer->synthesize(busy);
    std::mt19937_64 random(7);
    std::vector<double> micros;
    for (auto _ : state) {
        state.PauseTiming();
        core::Score edited = busy;
        const core::ScoreColumn& c = *edited.column(column.key);
        const core::Symbol& s = c.symbols[1 + 2 * (random() % (c.symbols.size() / 2))];
        const core::Edit edit =
            core::SetValueEdit{c.key, s.id, {core::Direction::Backward, core::Level::Low}};
        const core::EditSpan span = core::editSpan(edited, edit);
        (void)core::applyEdit(edited, edit);
        state.ResumeTiming();
        timedUpdate(*t.synthesizer, edited, span.column, span.begin, span.end, micros);
        state.PauseTiming();
        (void)t.synthesizer->update(busy, span.column, span.begin, span.end);
        state.ResumeTiming();
    }
    state.counters["edited_symbols"] = static_cast<double>((column.symbols.size() + 1) / 2);
    reportMillis(state, micros);
    (void)t.synthesizer->synthesize(t.notation);
}

// A drag as the editor does it: one symbol moved a grid step at a time, each step one update
// over the union of where it was and where it is (the editor's drag also cuts back what the
// symbol covers; here it is halved first so that it has room to move).
void BM_DragSteps(benchmark::State& state) {
    TenMinutes& t = tenMinutes();
    (void)t.synthesizer->synthesize(t.notation);
    std::mt19937_64 random(11);
    std::vector<double> micros;
    const std::int64_t grid = t.notation.settings.gridTicks();
    for (auto _ : state) {
        state.PauseTiming(); // only the update calls are timed, by the clock below
        const core::ScoreColumn& column = t.notation.columns[random() % t.notation.columns.size()];
        if (column.symbols.size() < 3) { // a symbol with neighbours on both sides is dragged
            state.ResumeTiming();
            continue;
        }
        const core::Symbol s = column.symbols[1 + random() % (column.symbols.size() - 2)];
        // Columns are full: the symbol is halved first, then moved into the room that leaves.
        for (int step = 1; step <= 4 && step * grid <= s.duration / 2; ++step) {
            core::Score moved = t.notation;
            if (!core::applyEdit(moved,
                                 core::ResizeEdit{column.key, s.id, s.start, s.duration / 2}) ||
                !core::applyEdit(moved, core::MoveEdit{column.key, s.id, step * grid}))
                break;
            const std::int64_t begin = s.start + (step - 1) * grid, end = s.end() + step * grid;
            timedUpdate(*t.synthesizer, moved, column.key, begin, end, micros);
        }
        (void)t.synthesizer->update(t.notation, column.key, s.start, s.end() + 4 * grid);
        state.ResumeTiming();
    }
    if (micros.empty()) {
        state.SkipWithError("no symbol could be moved");
        return;
    }
    state.counters["steps"] = static_cast<double>(micros.size());
    reportMillis(state, micros);
}

// The steps of the walk's support columns, as (column, symbol).
std::vector<std::pair<core::ColumnKey, core::Symbol>> stepsOf(const core::Score& score) {
    std::vector<std::pair<core::ColumnKey, core::Symbol>> out;
    for (core::Side side : {core::Side::Left, core::Side::Right})
        for (const core::Symbol& s : score.column({side, core::BodyPart::Support})->symbols)
            if (s.value.isDirection())
                out.push_back({{side, core::BodyPart::Support}, s});
    return out;
}

// An edit as the editor makes it (core/notation/supportedits: the weight kept), then one update
// per column it changed, each timed together as one regeneration.
void timedEditKeepingWeight(TenMinutes& t, core::Score& edited, const core::Edit& edit,
                            std::vector<double>& micros) {
    std::vector<core::EditSpan> spans;
    core::Result<std::vector<core::Edit>> expanded = core::editsKeepingWeight(edited, edit);
    if (!expanded)
        return; // refused: nothing to time
    for (const core::Edit& e : *expanded) {
        spans.push_back(core::editSpan(edited, e));
        (void)core::applyEdit(edited, e);
    }
    const auto start = std::chrono::steady_clock::now();
    for (const core::EditSpan& span : spans)
        benchmark::DoNotOptimize(t.synthesizer->update(edited, span.column, span.begin, span.end));
    micros.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
}

// One step of the ten-minute walk given another direction: the feet and the body re-planned, and
// every later frame offset (issue 13's bar: median 2 ms, p99 10 ms).
void BM_RegenerateAfterStepEdit(benchmark::State& state) {
    TenMinutes& t = tenMinutesOfWalking();
    (void)t.synthesizer->synthesize(t.notation);
    const auto steps = stepsOf(t.notation);
    std::mt19937_64 random(13);
    std::vector<double> micros;
    for (auto _ : state) {
        state.PauseTiming(); // only the update calls are timed, by the clock in timedEdit...
        core::Score edited = t.notation;
        const auto& [column, s] = steps[random() % steps.size()];
        const core::Direction turned = s.value.direction == core::Direction::Left
                                           ? core::Direction::Right
                                           : core::Direction::Left;
        timedEditKeepingWeight(t, edited, core::SetValueEdit{column, s.id, {turned, s.value.level}},
                               micros);
        (void)t.synthesizer->synthesize(t.notation); // back to the source
        state.ResumeTiming();
    }
    reportMillis(state, micros);
}

// One turn sign of the ten-minute walk given two eighths more: the body turned by the change
// about its support and every later frame turned with it (docs/supports.md section 7, "Turns").
void BM_RegenerateAfterTurnEdit(benchmark::State& state) {
    TenMinutes& t = tenMinutesOfWalking();
    (void)t.synthesizer->synthesize(t.notation);
    std::vector<std::pair<core::ColumnKey, core::Symbol>> turns;
    for (const core::ColumnKey& key : core::supportColumns())
        if (const core::ScoreColumn* c = t.notation.column(key))
            for (const core::Symbol& s : c->symbols)
                if (s.value.sign == core::Sign::Turn)
                    turns.push_back({key, s});
    if (turns.empty()) {
        state.SkipWithError("the walk has no turn");
        return;
    }
    std::mt19937_64 random(19);
    std::vector<double> micros;
    for (auto _ : state) {
        state.PauseTiming();
        core::Score edited = t.notation;
        const auto& [column, s] = turns[random() % turns.size()];
        timedEditKeepingWeight(
            t, edited,
            core::SetValueEdit{column, s.id,
                               core::SymbolValue::turn(s.value.turnEighths + 2, s.value.clockwise)},
            micros);
        (void)t.synthesizer->synthesize(t.notation);
        state.ResumeTiming();
    }
    reportMillis(state, micros);
}

// A step dragged later a grid step at a time, each drag step one regeneration (the editor's
// drag; the repaint is kg_bench_editor's).
void BM_DragStepOfWalk(benchmark::State& state) {
    TenMinutes& t = tenMinutesOfWalking();
    (void)t.synthesizer->synthesize(t.notation);
    const auto steps = stepsOf(t.notation);
    std::mt19937_64 random(17);
    std::vector<double> micros;
    const std::int64_t grid = t.notation.settings.gridTicks();
    for (auto _ : state) {
        state.PauseTiming();
        const auto& [column, s] = steps[random() % steps.size()];
        core::Score moved = t.notation;
        if (core::applyEdit(
                moved, core::ResizeEdit{column, s.id, s.start, std::max(grid, s.duration / 2)}))
            for (int step = 1; step <= 2; ++step)
                if (core::editsKeepingWeight(moved, core::MoveEdit{column, s.id, grid}))
                    timedEditKeepingWeight(t, moved, core::MoveEdit{column, s.id, grid}, micros);
        (void)t.synthesizer->synthesize(t.notation);
        state.ResumeTiming();
    }
    if (micros.empty()) {
        state.SkipWithError("no step could be moved");
        return;
    }
    state.counters["steps"] = static_cast<double>(micros.size());
    reportMillis(state, micros);
}

// Full synthesis with every column's symbols changed (the slowest case), in frames per second.
void BM_FullSynthesisEverythingEdited(benchmark::State& state) {
    TenMinutes& t = tenMinutes();
    core::Score edited = t.notation;
    for (core::ScoreColumn& column : edited.columns)
        for (core::Symbol& s : column.symbols)
            s.value = {core::Direction::Forward,
                       s.value.level == core::Level::High ? core::Level::Low : core::Level::High};
    for (auto _ : state)
        benchmark::DoNotOptimize(t.synthesizer->synthesize(edited));
    state.counters["frames_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations() * t.clip.frameCount), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_RegenerateAfterOneEdit)->Unit(benchmark::kMillisecond)->Iterations(500);
BENCHMARK(BM_RegenerateInEditedColumn)->Unit(benchmark::kMillisecond)->Iterations(100);
BENCHMARK(BM_DragSteps)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_RegenerateAfterStepEdit)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_RegenerateAfterTurnEdit)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_DragStepOfWalk)->Unit(benchmark::kMillisecond)->Iterations(100);
BENCHMARK(BM_FullSynthesisEverythingEdited)->Unit(benchmark::kMillisecond)->Iterations(2);

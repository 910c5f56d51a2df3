// Synthesis: regeneration after one edit on a 10-minute 120 fps clip (median and 99th
// percentile of the update call), and full synthesis in frames per second.

#include "benchfiles.h"

#include "bvh/bvhreader.h"
#include "bvh/skeleton.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "notation/scoreedit.h"
#include "synthesis/synthesizer.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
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

TenMinutes& tenMinutes() {
    static TenMinutes t = [] {
        TenMinutes in;
        in.clip = core::readBvhFile(bench::ladderPath()).value();
        const std::size_t frames = 10 * 60 * 120, stride = in.clip.channelCount();
        std::vector<double> source = in.clip.frames;
        in.clip.frames.resize(frames * stride);
        for (std::size_t f = 0; f < frames;
             ++f) // the ladder forwards and backwards, so it joins up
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
    }();
    return t;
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
BENCHMARK(BM_FullSynthesisEverythingEdited)->Unit(benchmark::kMillisecond)->Iterations(2);

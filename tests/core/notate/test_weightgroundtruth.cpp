// The weight against ground truth: a generated choreography of steps, holds, jumps and turns
// notates back to exactly the support symbols it was drawn from, at 120 and 30 frames a second,
// on the three skeleton families and both up axes.

#include "testsupport.h"
#include "weightgenerator.h"

#include "bvh/bvhreader.h"
#include "bvh/bvhwriter.h"
#include "bvh/skeleton.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"

#include <algorithm>
#include <sstream>

using namespace kg::core;
using kg::test::Family;
using kg::test::GeneratorSpec;
using kg::test::KnownSupport;

namespace {

std::string text(const ColumnKey& column, std::int64_t start, std::int64_t duration,
                 const SymbolValue& value) {
    std::ostringstream out;
    out << columnKeyText(column) << " " << start << "+" << duration << " " << valueText(value);
    return out.str();
}

struct Counts {
    int steps[3] = {0, 0, 0}; // by level
    int places = 0, holds = 0, jumps = 0;
    int turns[3] = {0, 0, 0}; // left foot, right foot, both or in the air
};

// What the choreography holds, so that a test over it cannot pass on a walk alone.
Counts countKinds(const std::vector<KnownSupport>& supports, std::int64_t end) {
    Counts c;
    std::vector<char> supported(static_cast<std::size_t>(end), 0);
    for (const KnownSupport& s : supports) {
        if (s.value.sign == Sign::Turn)
            ++c.turns[s.column.side == Side::Left ? 0 : (s.column.side == Side::Right ? 1 : 2)];
        else if (s.value.sign == Sign::Hold)
            ++c.holds;
        else {
            ++c.steps[static_cast<int>(s.value.level)];
            c.places += s.value.direction == Direction::Place;
        }
        if (s.value.sign != Sign::Turn)
            std::fill_n(supported.begin() + s.start, s.duration, 1);
    }
    for (std::int64_t t = 1; t < end; ++t)
        c.jumps +=
            !supported[static_cast<std::size_t>(t)] && supported[static_cast<std::size_t>(t - 1)];
    return c;
}

// The support symbols of the notated score, and those drawn, one line each, sorted.
std::pair<std::vector<std::string>, std::vector<std::string>> notateBack(const GeneratorSpec& spec,
                                                                         Counts& kinds) {
    const NotationSettings settings = NotationSettings::defaultsFor(1.0 / spec.fps);
    const kg::test::KnownWeight known = kg::test::randomWeight(spec, settings);
    Clip clip = kg::test::performWeight(spec, known);
    clip = readBvhText(writeBvhText(clip), "generated.bvh").value(); // as a user's file comes
    const MappingSuggestion suggestion = suggestMapping(clip);
    REQUIRE(suggestion.sure);
    const Skeleton skeleton = compileSkeleton(clip).value();
    NotatorJob job{&clip, &skeleton, &suggestion.mapping, settings, {}, {}};
    Result<Score> score = job.run();
    REQUIRE(score.ok());
    std::vector<std::string> got, want;
    for (const ColumnKey& key : supportColumns())
        if (const ScoreColumn* column = score->column(key))
            for (const Symbol& s : column->symbols)
                got.push_back(text(key, s.start, s.duration, s.value));
    for (const KnownSupport& s : known.supports)
        want.push_back(text(s.column, s.start, s.duration, s.value));
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    kinds = countKinds(known.supports, score->endTick());
    return {got, want};
}

} // namespace

TEST_CASE("supports: generated steps, holds, jumps and turns notate back to the drawn symbols",
          "[supports][groundtruth]") {
    const std::vector<GeneratorSpec> specs = {
        {Family::Cmu, {2, 1, 0}, UpAxis::Y, 120, 4800, 0, 0, 21},
        {Family::Mixamo, {0, 1, 2}, UpAxis::Y, 30, 1200, 0, 0, 22},
        {Family::Bandai, {2, 0, 1}, UpAxis::Z, 120, 4800, 0, 0, 23},
        {Family::Cmu, {1, 0, 2}, UpAxis::Z, 30, 1200, 0, 0, 24},
        {Family::Mixamo, {1, 2, 0}, UpAxis::Y, 120, 4800, 0, 0, 25},
        {Family::Bandai, {0, 2, 1}, UpAxis::Y, 30, 1200, 0, 0, 26},
    };
    Counts all;
    std::vector<GeneratorSpec> runs; // four choreographies on each
    for (std::uint64_t k = 0; k < 4; ++k)
        for (GeneratorSpec spec : specs) {
            spec.seed += 100 * k;
            runs.push_back(spec);
        }
    for (const GeneratorSpec& spec : runs) {
        INFO("family " << static_cast<int>(spec.family) << " up " << upAxisName(spec.up) << " fps "
                       << spec.fps << " seed " << spec.seed);
        Counts kinds;
        const auto [got, want] = notateBack(spec, kinds);
        std::vector<std::string> missing, extra;
        std::set_difference(want.begin(), want.end(), got.begin(), got.end(),
                            std::back_inserter(missing));
        std::set_difference(got.begin(), got.end(), want.begin(), want.end(),
                            std::back_inserter(extra));
        for (const std::string& m : missing)
            UNSCOPED_INFO("missing " << m);
        for (const std::string& m : extra)
            UNSCOPED_INFO("extra " << m);
        for (const std::string& m : missing)
            UNSCOPED_INFO("drawn, not notated: " << m);
        for (const std::string& m : extra)
            UNSCOPED_INFO("notated, not drawn: " << m);
        CHECK(missing.empty());
        CHECK(extra.empty());
        for (int i = 0; i < 3; ++i) {
            all.steps[i] += kinds.steps[i];
            all.turns[i] += kinds.turns[i];
        }
        all.places += kinds.places;
        all.holds += kinds.holds;
        all.jumps += kinds.jumps;
    }
    // Every kind of support was drawn.
    for (int i = 0; i < 3; ++i) {
        CHECK(all.steps[i] > 0);
        CHECK(all.turns[i] > 0);
    }
    CHECK(all.places > 0);
    CHECK(all.holds > 0);
    CHECK(all.jumps > 0);
}

#pragma once
// The notator (the forward translation, docs/rules.md sections 3 to 5): motion to score. A
// stateless job over the compiled skeleton and the clip's frames.

#include "bvh/skeleton.h"
#include "notate/framelabeller.h"
#include "notate/supportsampler.h"
#include "notation/score.h"

#include <functional>
#include <glm/vec3.hpp>
#include <vector>

namespace kg::core {

// The version of the rules the notator writes by (docs/notation.md, "The rules' version"): raised
// whenever a change makes it write another score for the same motion and settings, so that what
// was notated under other rules (a library's files) is notated again.
inline constexpr int kNotationRules = 2;

struct NotatorJob {
    const Clip* clip = nullptr;
    const Skeleton* skeleton = nullptr; // compiled from *clip
    const JointMapping* mapping = nullptr;
    NotationSettings settings; // NotationSettings::defaultsFor(clip->frameTime) usually
    SourceMotion source;       // recorded in the score (path, hash); frames are taken from the clip
    // Called now and then with the share done (0 to 1); returning false cancels the job.
    std::function<bool(double)> progress;

    // Names what is wrong: no clip or skeleton, a skeleton of another clip, bad settings, a
    // mapping that does not resolve on the clip.
    Status validate() const;
    // The score: facing per frame, every mapped column's symbols, and when both legs are mapped
    // the support columns (docs/supports.md), the leg gesture columns empty where that leg
    // supports. Fails as validate() does, or with "cancelled" when progress() said so.
    Result<Score> run() const;

    // The labels before segmentation: per mapped column (in staff order), the frames where its
    // label (with hysteresis) changes. For comparing with other notations frame by frame.
    struct ColumnLabels;
    Result<std::vector<ColumnLabels>> labels() const;
    // What the notation measured in every frame of every mapped column (staff order): the
    // source's directions and labels, for the synthesizer. Fails as run() does.
    Result<std::vector<ColumnTrace>> trace() const;

private:
    void describeSource(Score& score) const; // the score's source, mapping, settings and facing
    // The support columns from the sampled frames; the leg gestures emptied where they support.
    Status notateSupports(Score& score, const ResolvedMapping& resolved,
                          const SupportSampler& sampled) const;
    Status classifyFrames(Score& score, std::vector<ColumnLabels>& columns,
                          std::vector<ColumnTrace>* traces,
                          SupportSampler* sampler = nullptr) const;
};

struct NotatorJob::ColumnLabels {
    ColumnKey column;
    std::vector<LabelChange> changes;
};

// Label changes to symbols (docs/rules.md section 5): runs of equal labels, boundaries
// snapped to the grid, zero-length runs dropped, equal neighbours merged. Ids from `nextId` on.
std::vector<Symbol> segmentChanges(const std::vector<LabelChange>& changes, std::int64_t frames,
                                   const NotationSettings& settings, std::uint64_t& nextId);

// Labels per frame to symbols (docs/rules.md section 5): runs of equal labels, boundaries
// snapped to the grid, zero-length runs dropped, equal neighbours merged. Ids from `nextId` on.
std::vector<Symbol> segmentLabels(const std::vector<SymbolValue>& labels,
                                  const NotationSettings& settings, std::uint64_t& nextId);

} // namespace kg::core

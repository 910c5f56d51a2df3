// synthesize and roundtrip: from a score back to motion.

#include "args.h"
#include "commands.h"
#include "loading.h"

#include "bvh/bvhwriter.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "notation/lndfile.h"
#include "synthesis/synthesissetup.h"
#include "util/atomicfile.h"

#include <cmath>
#include <filesystem>
#include <iostream>

namespace kg::cli {
namespace {

constexpr const char* kSynthesizeHelp =
    R"(usage: kinetograph-cli synthesize SCORE.lnd -o OUT.bvh [--source FILE.bvh] [--template FILE] [--force]

Turns the score back into motion and writes it as BVH with the source's hierarchy, names,
offsets, channel orders, frame count and frame time. The source is the one the score records
(a relative path is tried from the working folder, then from the score's folder) unless
--source names another; a source whose content differs from the recorded hash is refused
unless --force. The conversion template is the built-in default unless --template names one.
)";

constexpr const char* kRoundtripHelp =
    R"(usage: kinetograph-cli roundtrip FILE.bvh [--mapping MAP.json | --accept-suggestion]

Notates the file with the given or the suggested mapping, synthesizes the unedited score, and
prints the largest difference between a synthesized and a source channel value (0 when right).
A suggestion not sure of a column is refused as notate refuses it (exit 2).
)";

std::string sourcePath(const Args& args, const core::Score& score, const std::string& scorePath) {
    if (auto given = args.value("--source"))
        return *given;
    return core::locateSource(score, scorePath);
}

} // namespace

int runSynthesize(const Arguments& argv) {
    Start start = startCommand(argv, {{"-o", "--source", "--template"}, {"--force"}}, "synthesize",
                               kSynthesizeHelp, 1, true);
    if (!start.args)
        return start.exitCode;
    const Args* args = &*start.args;
    const std::optional<std::string> output = args->value("-o");
    const std::string& scorePath = args->positionals[0];
    core::Result<core::Score> score = core::loadScoreFile(scorePath);
    if (failed(score))
        return kBadInput;
    const std::string path = sourcePath(*args, *score, scorePath);
    auto source = core::prepareSource(*score, path, args->has("--force"));
    if (failed(source))
        return kBadInput;
    core::ConversionTemplate conversion = core::ConversionTemplate::standard();
    if (auto file = args->value("--template")) {
        core::Result<core::ConversionTemplate> loaded = core::ConversionTemplate::load(*file);
        if (failed(loaded))
            return kBadInput;
        conversion = *loaded;
    }
    const core::PreparedSource& prepared = **source;
    auto synthesizer = core::startSynthesizer({.source = &prepared.clip,
                                               .skeleton = &prepared.skeleton,
                                               .sourceNotation = &prepared.reference,
                                               .conversion = &conversion},
                                              *score);
    if (!synthesizer) {
        std::cerr << scorePath << ": error: " << synthesizer.error().message << "\n";
        return kBadInput;
    }
    if (core::Status s = core::writeBvhFile((*synthesizer)->clip(), *output); failed(s))
        return kBadInput;
    return kDone;
}

int runRoundtrip(const Arguments& argv) {
    ClipStart start =
        startWithClip(argv, {{"--position-rule", "--mapping"}, {"--accept-suggestion"}},
                      "roundtrip", kRoundtripHelp);
    if (!start.clip)
        return start.exitCode;
    const Args* args = &*start.args;
    std::optional<core::Clip>& clip = start.clip;
    const std::optional<core::JointMapping> chosen =
        chooseMapping(*args, *clip, args->positionals[0]);
    if (!chosen)
        return kBadInput;
    const core::JointMapping& mapping = *chosen;
    core::Result<core::Skeleton> skeleton = core::compileSkeleton(*clip);
    if (failed(skeleton))
        return kBadInput;
    const core::NotatorJob job{.clip = &*clip,
                               .skeleton = &*skeleton,
                               .mapping = &mapping,
                               .settings = core::NotationSettings::defaultsFor(clip->frameTime)};
    core::Result<core::Score> score = job.run();
    auto synthesizer =
        score ? core::startSynthesizer({.source = &*clip,
                                        .skeleton = &*skeleton,
                                        .sourceNotation = &*score,
                                        .conversion = &core::ConversionTemplate::standard()},
                                       *score)
              : core::Result<std::unique_ptr<core::Synthesizer>>(score.error());
    if (!synthesizer) {
        std::cerr << args->positionals[0] << ": error: " << synthesizer.error().message << "\n";
        if (!score)
            hintAtMapping(*args, args->positionals[0]);
        return kBadInput;
    }
    double largest = 0.0;
    const std::vector<double>& frames = (*synthesizer)->frames();
    for (std::size_t i = 0; i < frames.size(); ++i)
        largest = std::max(largest, std::fabs(frames[i] - clip->frames[i]));
    std::cout << largest << "\n";
    return kDone;
}

} // namespace kg::cli

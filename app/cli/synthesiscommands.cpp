// synthesize and roundtrip: from a score back to motion.

#include "args.h"
#include "commands.h"
#include "loading.h"

#include "bvh/bvhwriter.h"
#include "notation/lndfile.h"
#include "translate/mappingsuggest.h"
#include "translate/notator.h"
#include "translate/synthesizer.h"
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

constexpr const char* kRoundtripHelp = R"(usage: kinetograph-cli roundtrip FILE.bvh

Notates the file with the suggested mapping, synthesizes the unedited score, and prints the
largest difference between a synthesized and a source channel value (0 when right).
)";

std::string sourcePath(const Args& args, const core::Score& score, const std::string& scorePath) {
    if (auto given = args.value("--source"))
        return *given;
    return core::locateSource(score, scorePath);
}

// The source notated with the score's own mapping and settings: the reference for "unchanged".
core::Result<core::Score> notateSource(const core::Clip& clip, const core::Skeleton& skeleton,
                                       const core::Score& score) {
    core::NotatorJob job{&clip, &skeleton, &score.mapping, score.settings, score.source, {}};
    return job.run();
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
    if (!score) {
        std::cerr << score.error().format("error") << "\n";
        return kBadInput;
    }
    const std::string path = sourcePath(*args, *score, scorePath);
    core::Result<std::string> bytes = core::readWholeFile(path);
    if (!bytes) {
        std::cerr << bytes.error().format("error") << "\n";
        return kBadInput;
    }
    if (core::contentHash(*bytes) != score->source.hash && !args->has("--force")) {
        std::cerr << path
                  << ": error: this is not the motion the score was made from (its content hash is "
                  << core::contentHash(*bytes) << ", the score records " << score->source.hash
                  << "); use --force to synthesize anyway\n";
        return kBadInput;
    }
    core::BvhReadOptions options;
    options.positionRule = score->mapping.positionRule;
    core::Result<core::Clip> clip = core::readMotionText(*bytes, path, options);
    if (!clip) {
        std::cerr << clip.error().format("error") << "\n";
        return kBadInput;
    }
    core::ConversionTemplate conversion = core::ConversionTemplate::standard();
    if (auto file = args->value("--template")) {
        core::Result<core::ConversionTemplate> loaded = core::ConversionTemplate::load(*file);
        if (!loaded) {
            std::cerr << loaded.error().format("error") << "\n";
            return kBadInput;
        }
        conversion = *loaded;
    }
    core::Result<core::Skeleton> skeleton = core::compileSkeleton(*clip);
    core::Result<core::Score> reference = skeleton ? notateSource(*clip, *skeleton, *score)
                                                   : core::Result<core::Score>(skeleton.error());
    if (!reference) {
        std::cerr << path << ": error: " << reference.error().message << "\n";
        return kBadInput;
    }
    auto synthesizer = core::Synthesizer::create({&*clip, &*skeleton, &*reference, &conversion});
    core::Status done =
        synthesizer ? (*synthesizer)->synthesize(*score) : core::Status(synthesizer.error());
    if (!done) {
        std::cerr << scorePath << ": error: " << done.error().message << "\n";
        return kBadInput;
    }
    if (core::Status s = core::writeBvhFile((*synthesizer)->clip(), *output); !s) {
        std::cerr << s.error().format("error") << "\n";
        return kBadInput;
    }
    return kDone;
}

int runRoundtrip(const Arguments& argv) {
    ClipStart start = startWithClip(argv, {{"--position-rule"}, {}}, "roundtrip", kRoundtripHelp);
    if (!start.clip)
        return start.exitCode;
    const Args* args = &*start.args;
    std::optional<core::Clip>& clip = start.clip;
    const core::JointMapping mapping = core::suggestMapping(*clip).mapping;
    core::Result<core::Skeleton> skeleton = core::compileSkeleton(*clip);
    if (!skeleton) {
        std::cerr << skeleton.error().format("error") << "\n";
        return kBadInput;
    }
    core::NotatorJob job{
        &*clip, &*skeleton, &mapping, core::NotationSettings::defaultsFor(clip->frameTime), {}, {}};
    core::Result<core::Score> score = job.run();
    auto synthesizer = score ? core::Synthesizer::create({&*clip, &*skeleton, &*score,
                                                          &core::ConversionTemplate::standard()})
                             : core::Result<std::unique_ptr<core::Synthesizer>>(score.error());
    core::Status done =
        synthesizer ? (*synthesizer)->synthesize(*score) : core::Status(synthesizer.error());
    if (!done) {
        std::cerr << args->positionals[0] << ": error: " << done.error().message << "\n";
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

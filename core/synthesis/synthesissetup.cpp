#include "synthesis/synthesissetup.h"

#include "capture/motionfile.h"
#include "util/atomicfile.h"
#include "util/contenthash.h"

namespace kg::core {

bool isRecordedSource(const Score& score, std::string_view bytes) {
    return contentHash(bytes) == score.source.hash;
}

Result<std::string> readRecordedSource(const Score& score, const std::string& path, bool force) {
    Result<std::string> bytes = readWholeFile(path);
    if (!bytes || force || isRecordedSource(score, *bytes))
        return bytes;
    return Error{.code = ErrorCode::Invalid,
                 .message = "this is not the motion the score was made from (its content hash "
                            "is " +
                            contentHash(*bytes) + ", the score records " + score.source.hash +
                            "); use --force to synthesize anyway",
                 .file = path};
}

Result<Score> notateReference(const Clip& clip, const Skeleton& skeleton, const Score& score,
                              const std::function<bool(double)>& progress) {
    const NotatorJob job{.clip = &clip,
                         .skeleton = &skeleton,
                         .mapping = &score.mapping,
                         .settings = score.settings,
                         .source = score.source,
                         .progress = progress};
    return job.run();
}

Result<std::unique_ptr<Synthesizer>> startSynthesizer(const SynthesisInput& input,
                                                      const Score& edited) {
    Result<std::unique_ptr<Synthesizer>> synthesizer = Synthesizer::create(input);
    if (!synthesizer)
        return synthesizer;
    if (Status done = (*synthesizer)->synthesize(edited); !done)
        return done.error();
    return synthesizer;
}

Result<std::unique_ptr<PreparedSource>> prepareSource(const Score& score, const std::string& path,
                                                      bool force) {
    Result<std::string> bytes = readRecordedSource(score, path, force);
    if (!bytes)
        return bytes.error();
    BvhReadOptions options;
    options.positionRule = score.mapping.positionRule;
    Result<Clip> clip = readMotionText(*bytes, path, options);
    if (!clip)
        return clip.error();
    auto prepared = std::make_unique<PreparedSource>();
    prepared->clip = std::move(clip).value();
    Result<Skeleton> skeleton = compileSkeleton(prepared->clip);
    if (!skeleton)
        return Error{
            .code = skeleton.error().code, .message = skeleton.error().message, .file = path};
    prepared->skeleton = std::move(skeleton).value();
    Result<Score> reference = notateReference(prepared->clip, prepared->skeleton, score);
    if (!reference)
        return Error{
            .code = reference.error().code, .message = reference.error().message, .file = path};
    prepared->reference = std::move(reference).value();
    return prepared;
}

} // namespace kg::core

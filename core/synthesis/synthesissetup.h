#pragma once
// Setting synthesis up, once for every caller (the command-line tool and the editor): find and
// check the source a score was made from, compile its skeleton, notate it again as the reference
// for "unchanged", and start a synthesizer on the edited score.

#include "notate/notator.h"
#include "synthesis/synthesizer.h"

#include <memory>
#include <string>
#include <string_view>

namespace kg::core {

// Whether `bytes` are the content the score's source records (its content hash).
bool isRecordedSource(const Score& score, std::string_view bytes);

// Reads the motion at `path` and checks it is the score's source. Fails with the reading error,
// or, unless `force`, with one naming `path` when the content differs from the recorded one.
Result<std::string> readRecordedSource(const Score& score, const std::string& path, bool force);

// The source notated again with the score's own mapping, settings and source record: what
// synthesis compares the edited score with. `progress` as NotatorJob's.
Result<Score> notateReference(const Clip& clip, const Skeleton& skeleton, const Score& score,
                              const std::function<bool(double)>& progress = {});

// A synthesizer on `input` that has synthesized `edited` once. Fails as Synthesizer::create
// and Synthesizer::synthesize do.
Result<std::unique_ptr<Synthesizer>> startSynthesizer(const SynthesisInput& input,
                                                      const Score& edited);

// A score's source, read, checked and prepared: what a synthesizer of it reads. The members keep
// their addresses (the object is only handed out behind a unique_ptr).
struct PreparedSource {
    Clip clip;
    Skeleton skeleton;
    Score reference; // the clip notated with the score's mapping and settings
};

// readRecordedSource, then the clip read with the mapping's position rule, its skeleton and the
// reference notation. The error names the file.
Result<std::unique_ptr<PreparedSource>> prepareSource(const Score& score, const std::string& path,
                                                      bool force);

} // namespace kg::core

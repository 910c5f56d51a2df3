// The LabanotationSuite's JSON scores: export a score for its robot player, and import one of its
// scores into a score notated here from the same capture (docs/capture.md).

#include "args.h"
#include "commands.h"

#include "notation/lndfile.h"
#include "notation/suitescore.h"
#include "util/atomicfile.h"

#include <iostream>

namespace kg::cli {
namespace {

constexpr const char* kExportHelp =
    R"(usage: kinetograph-cli suite-export SCORE.lnd -o OUT.json [--name NAME]

Writes the score's head and arm columns as a LabanotationSuite JSON score (keyframes in
milliseconds, its "elbow" being the upper arm and its "wrist" the lower arm), which its robot
player reads. NAME is the gesture's name in the file (default: OUT's name without .json).
)";

constexpr const char* kImportHelp =
    R"(usage: kinetograph-cli suite-import SUITE.json SCORE.lnd -o OUT.lnd

Puts the keyframes of a LabanotationSuite JSON score into SCORE.lnd, a score notated here from the
same capture (kinetograph-cli notate CAPTURE.csv --torso-frame), replacing its head and arm
columns: OUT.lnd then synthesizes the suite's notation as motion.
)";

} // namespace

int runSuiteExport(const Arguments& argv) {
    Start start = startCommand(argv, {{"-o", "--name"}, {}}, "suite-export", kExportHelp, 1, true);
    if (!start.args)
        return start.exitCode;
    const Args& args = *start.args;
    core::Result<core::Score> score = core::loadScoreFile(args.positionals[0]);
    if (failed(score))
        return kBadInput;
    const std::string output = *args.value("-o");
    std::string name = args.value("--name").value_or(output);
    if (!args.value("--name")) {
        name = name.substr(name.find_last_of('/') + 1);
        if (name.size() > 5 && name.substr(name.size() - 5) == ".json")
            name.resize(name.size() - 5);
    }
    if (core::Status written =
            core::writeFileAtomically(output, core::suiteScoreText(*score, name));
        failed(written))
        return kBadInput;
    return kDone;
}

int runSuiteImport(const Arguments& argv) {
    Start start = startCommand(argv, {{"-o"}, {}}, "suite-import", kImportHelp, 2, true);
    if (!start.args)
        return start.exitCode;
    const Args& args = *start.args;
    core::Result<core::SuiteScore> suite = core::readSuiteScoreFile(args.positionals[0]);
    if (failed(suite))
        return kBadInput;
    core::Result<core::Score> score = core::loadScoreFile(args.positionals[1]);
    if (failed(score))
        return kBadInput;
    for (const core::ColumnKey& key : core::applySuiteScore(*suite, *score))
        std::cerr << "kinetograph-cli: the score has no column " << core::columnKeyText(key)
                  << " (not mapped): the suite's is left out\n";
    if (core::Status saved = core::saveScoreFile(*score, *args.value("-o")); failed(saved))
        return kBadInput;
    return kDone;
}

} // namespace kg::cli

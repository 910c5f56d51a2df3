#include "loading.h"

#include <iostream>

namespace kg::cli {

std::optional<core::BvhReadOptions> readOptions(const Args& args) {
    core::BvhReadOptions options;
    if (auto rule = args.value("--position-rule")) {
        if (*rule == "replace")
            options.positionRule = core::PositionRule::Replace;
        else if (*rule == "add")
            options.positionRule = core::PositionRule::Add;
        else {
            std::cerr << "kinetograph-cli: --position-rule takes replace or add, not '" << *rule
                      << "'\n";
            return std::nullopt;
        }
    }
    return options;
}

std::optional<core::Clip> clipFromArgs(const Args& args, int& exitCode) {
    std::optional<core::BvhReadOptions> options = readOptions(args);
    if (!options) {
        exitCode = kUsage;
        return std::nullopt;
    }
    std::optional<core::Clip> clip = loadClip(args.positionals.at(0), *options);
    if (!clip)
        exitCode = kBadInput;
    return clip;
}

ClipStart startWithClip(const std::vector<std::string>& argv, const OptionSpec& spec,
                        const char* command, const char* help, bool needsOutput) {
    Start start = startCommand(argv, spec, command, help, 1, needsOutput);
    ClipStart out{std::move(start.args), std::nullopt, start.exitCode};
    if (out.args)
        out.clip = clipFromArgs(*out.args, out.exitCode);
    return out;
}

std::optional<core::Clip> loadClip(const std::string& path, const core::BvhReadOptions& options) {
    core::Result<core::Clip> clip = core::readMotionFile(path, options);
    if (!clip) {
        std::cerr << clip.error().format("error") << "\n";
        return std::nullopt;
    }
    return std::move(clip).value();
}

} // namespace kg::cli

#include "loading.h"

#include "commands.h"
#include "mapping/mappingsuggest.h"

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

std::optional<core::JointMapping> chooseMapping(const Args& args, const core::Clip& clip,
                                                const std::string& path) {
    if (auto file = args.value("--mapping")) {
        core::Result<core::JointMapping> mapping = core::loadMappingFile(*file);
        if (!mapping) {
            std::cerr << mapping.error().format("error") << "\n";
            return std::nullopt;
        }
        return *mapping;
    }
    const core::MappingSuggestion suggestion = core::suggestMapping(clip);
    if (suggestion.sure || args.has("--accept-suggestion")) {
        reportUnmapped(suggestion);
        return suggestion.mapping;
    }
    std::cerr << path << ": error: the suggested joint mapping is not sure";
    const std::vector<core::ColumnEvidence> doubts = suggestion.doubts();
    if (!doubts.empty())
        std::cerr << "; in doubt:";
    std::cerr << "\n";
    for (const core::ColumnEvidence& doubt : doubts)
        std::cerr << "  " << core::columnKeyText(doubt.column) << ": " << doubt.why << "\n";
    if (!suggestion.unresolved.empty())
        std::cerr << "  " << suggestion.unresolved << "\n";
    std::cerr << "Give a mapping with --mapping MAP.json (kinetograph-cli mapping " << path
              << " -o MAP.json writes the suggestion to edit; the editor's mapping dialog saves "
                 "presets), or go ahead with the suggestion with --accept-suggestion.\n";
    return std::nullopt;
}

void hintAtMapping(const Args& args, const std::string& path) {
    if (auto file = args.value("--mapping"))
        std::cerr << "The mapping " << *file
                  << " does not fit this skeleton: correct it, write one "
                  << "for it with kinetograph-cli mapping " << path
                  << " -o MAP.json, or leave --mapping out to use the suggestion.\n";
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

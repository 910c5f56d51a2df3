#pragma once
// A small argument parser for the subcommands: positionals, "--name value" and "--flag".

#include "util/result.h"

#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace kg::cli {

enum Exit { kDone = 0, kUsage = 1, kBadInput = 2 };

// True when `result` failed, having printed its error as "file:line:col: error: message" on
// standard error: `if (failed(score)) return kBadInput;`.
template <class T> bool failed(const core::Result<T>& result) {
    if (result)
        return false;
    std::cerr << result.error().format("error") << "\n";
    return true;
}

struct Args {
    std::vector<std::string> positionals;
    std::multimap<std::string, std::string> values; // in the order given (multimap keeps it)
    std::vector<std::pair<std::string, std::string>> ordered; // every option with its value
    std::set<std::string> flags;
    bool help = false;

    std::optional<std::string> value(const std::string& name) const;
    bool has(const std::string& flag) const { return flags.count(flag) > 0; }
};

struct OptionSpec {
    std::set<std::string> withValue; // e.g. "-o", "--every"
    std::set<std::string> flags;     // e.g. "--json"
};

// Parses argv after the subcommand. On a wrong option, prints why to stderr and returns nullopt.
std::optional<Args> parseArgs(const std::vector<std::string>& argv, const OptionSpec& spec,
                              const char* command);

// The common start of a subcommand: parses argv, answers --help (exit 0), and checks that there
// are `positionals` positional arguments and, when `needsOutput`, a -o (else usage, exit 1).
// Holds the arguments, or the exit code to return at once.
struct Start {
    std::optional<Args> args;
    int exitCode = kDone;
};
Start startCommand(const std::vector<std::string>& argv, const OptionSpec& spec,
                   const char* command, const char* help, std::size_t positionals,
                   bool needsOutput = false);

// Parses a whole number >= minimum; nullopt (with a message on stderr) otherwise.
std::optional<long long> parseCount(const std::string& text, const char* option, long long minimum);

} // namespace kg::cli

#include "args.h"

#include <charconv>
#include <iostream>

namespace kg::cli {

std::optional<std::string> Args::value(const std::string& name) const {
    std::optional<std::string> last;
    auto [begin, end] = values.equal_range(name);
    for (auto it = begin; it != end; ++it)
        last = it->second;
    return last;
}

std::optional<Args> parseArgs(const std::vector<std::string>& argv, const OptionSpec& spec,
                              const char* command) {
    Args args;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a == "--help" || a == "-h") {
            args.help = true;
        } else if (spec.withValue.count(a)) {
            if (i + 1 >= argv.size()) {
                std::cerr << "kinetograph-cli " << command << ": " << a << " needs a value\n";
                return std::nullopt;
            }
            args.values.emplace(a, argv[i + 1]);
            args.ordered.emplace_back(a, argv[i + 1]);
            ++i;
        } else if (spec.flags.count(a)) {
            args.flags.insert(a);
        } else if (a.size() > 1 && a[0] == '-') {
            std::cerr << "kinetograph-cli " << command << ": unknown option '" << a
                      << "' (see --help)\n";
            return std::nullopt;
        } else {
            args.positionals.push_back(a);
        }
    }
    return args;
}

Start startCommand(const std::vector<std::string>& argv, const OptionSpec& spec,
                   const char* command, const char* help, std::size_t positionals,
                   bool needsOutput) {
    std::optional<Args> args = parseArgs(argv, spec, command);
    if (!args)
        return {std::nullopt, kUsage};
    if (args->help) {
        std::cout << help;
        return {std::nullopt, kDone};
    }
    if (args->positionals.size() != positionals || (needsOutput && !args->value("-o"))) {
        std::cerr << help;
        return {std::nullopt, kUsage};
    }
    return {std::move(args), kDone};
}

std::optional<long long> parseCount(const std::string& text, const char* option,
                                    long long minimum) {
    long long value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < minimum) {
        std::cerr << "kinetograph-cli: " << option << " needs a whole number of at least "
                  << minimum << ", not '" << text << "'\n";
        return std::nullopt;
    }
    return value;
}

} // namespace kg::cli

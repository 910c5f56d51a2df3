// render: the score laid out on pages (or its whole staff) as PDF, SVG or PNG, without a window.
// The the other commands must not load (a tiny `info` would spend most of its time loading Qt), so
// it lives in its own program, kinetograph-render, built beside kinetograph-cli in the Qt build:
// this command checks the arguments and hands over to it. Without it (a build without Qt) it
// says that render is not built in.

#include "args.h"
#include "commands.h"
#include "renderrequest.h"

#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace kg::cli {
namespace {

// kinetograph-render in the folder this program was started from; empty when it is not there.
std::filesystem::path renderProgram() {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error)
        return {};
    std::filesystem::path program = self.parent_path() / "kinetograph-render";
    return std::filesystem::exists(program, error) ? program : std::filesystem::path{};
}

} // namespace

int runRender(const Arguments& argv) {
    RenderStart start = parseRenderRequest(argv);
    if (!start.request)
        return start.exitCode;
    const std::filesystem::path program = renderProgram();
    if (program.empty()) {
        std::cerr << "kinetograph-cli: render is not built in (no kinetograph-render beside this "
                     "kinetograph-cli: it was built without Qt)\n";
        return kUsage;
    }
    // The same arguments, checked already; kinetograph-render reads them with the same parser.
    std::vector<std::string> texts{program.string()};
    texts.insert(texts.end(), argv.begin(), argv.end());
    std::vector<char*> args;
    for (std::string& text : texts)
        args.push_back(text.data());
    args.push_back(nullptr);
    ::execv(texts[0].c_str(), args.data());
    std::cerr << "kinetograph-cli: error: could not start " << texts[0] << "\n";
    return kBadInput;
}

} // namespace kg::cli

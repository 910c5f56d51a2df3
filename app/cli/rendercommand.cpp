// render: the staff of a score as SVG, PDF or PNG, without a window. The drawing needs Qt, which
// the other commands must not load (a tiny `info` would spend most of its time loading Qt), so
// it lives in its own program, kinetograph-render, built beside kinetograph-cli in the Qt build:
// this command checks the arguments and hands over to it. Without it (a build without Qt) it
// says that render is not built in.

#include "args.h"
#include "commands.h"

#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace kg::cli {
namespace {

constexpr const char* kRenderHelp =
    R"(usage: kinetograph-cli render SCORE.lnd -o FILE.svg|FILE.pdf|FILE.png

Draws the score's staff (the same drawing as the editor's) into an SVG, PDF or PNG file, chosen
by the extension. Needs no display.
)";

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
    Start start = startCommand(argv, {{"-o"}, {}}, "render", kRenderHelp, 1, true);
    if (!start.args)
        return start.exitCode;
    const std::filesystem::path program = renderProgram();
    if (program.empty()) {
        std::cerr << "kinetograph-cli: render is not built in (no kinetograph-render beside this "
                     "kinetograph-cli: it was built without Qt)\n";
        return kUsage;
    }
    std::string programText = program.string();
    std::string score = start.args->positionals[0];
    std::string flag = "-o";
    std::string output = *start.args->value("-o");
    char* args[] = {programText.data(), score.data(), flag.data(), output.data(), nullptr};
    ::execv(programText.c_str(), args);
    std::cerr << "kinetograph-cli: error: could not start " << programText << "\n";
    return kBadInput;
}

} // namespace kg::cli

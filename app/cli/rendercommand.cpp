// render: the staff of a score as SVG, PDF or PNG, without a window. In a build without Qt it
// says that it is not built in.

#include "args.h"
#include "commands.h"

#include <iostream>

#ifdef KG_CLI_RENDER
#include "notation/lndfile.h"
#include "widgets/staffexport.h"

#include <QApplication>
#include <cstdlib>
#include <unistd.h>
#endif

namespace kg::cli {
namespace {

constexpr const char* kRenderHelp =
    R"(usage: kinetograph-cli render SCORE.lnd -o FILE.svg|FILE.pdf|FILE.png

Draws the score's staff (the same drawing as the editor's) into an SVG, PDF or PNG file, chosen
by the extension. Needs no display.
)";

} // namespace

int runRender(const Arguments& argv) {
    Start start = startCommand(argv, {{"-o"}, {}}, "render", kRenderHelp, 1, true);
    if (!start.args)
        return start.exitCode;
#ifdef KG_CLI_RENDER
    const Args* args = &*start.args;
    core::Result<core::Score> score = core::loadScoreFile(args->positionals[0]);
    if (!score) {
        std::cerr << score.error().format("error") << "\n";
        return kBadInput;
    }
    if (!std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1); // no display needed
    char runtime[] = "/tmp/kg-runtime-XXXXXX"; // Qt wants a private runtime folder; an empty one
    const bool ownRuntime = !std::getenv("XDG_RUNTIME_DIR") && ::mkdtemp(runtime);
    if (ownRuntime)
        setenv("XDG_RUNTIME_DIR", runtime, 1);
    int argc = 1;
    char name[] = "kinetograph-cli";
    char* argvQt[] = {name, nullptr};
    QApplication app(argc, argvQt); // the staff is a QGraphicsScene: widgets need a QApplication
    core::Status written = widgets::exportStaff(*score, QString::fromStdString(*args->value("-o")));
    if (ownRuntime)
        ::rmdir(runtime);
    if (!written) {
        std::cerr << written.error().format("error") << "\n";
        return kBadInput;
    }
    return kDone;
#else
    std::cerr
        << "kinetograph-cli: render is not built in (this kinetograph-cli was built without Qt)\n";
    return kUsage;
#endif
}

} // namespace kg::cli

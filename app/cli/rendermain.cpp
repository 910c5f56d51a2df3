// kinetograph-render SCORE.lnd -o FILE.svg|FILE.pdf|FILE.png: the staff drawn without a window.
// Started by `kinetograph-cli render` (which checks the arguments first), so that only this
// program loads Qt. Exit codes as kinetograph-cli's: 0 done, 1 wrong usage, 2 bad input.

#include "args.h"

#include "notation/lndfile.h"
#include "widgets/staffexport.h"

#include <QApplication>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <unistd.h>

int main(int argc, char** argv) {
    if (argc != 4 || std::strcmp(argv[2], "-o") != 0) {
        std::cerr << "usage: kinetograph-render SCORE.lnd -o FILE.svg|FILE.pdf|FILE.png\n";
        return kg::cli::kUsage;
    }
    kg::core::Result<kg::core::Score> score = kg::core::loadScoreFile(argv[1]);
    if (!score) {
        std::cerr << score.error().format("error") << "\n";
        return kg::cli::kBadInput;
    }
    if (!std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1); // no display needed
    char runtime[] = "/tmp/kg-runtime-XXXXXX"; // Qt wants a private runtime folder; an empty one
    const bool ownRuntime = !std::getenv("XDG_RUNTIME_DIR") && ::mkdtemp(runtime);
    if (ownRuntime)
        setenv("XDG_RUNTIME_DIR", runtime, 1);
    int qtArgc = 1;
    QApplication app(qtArgc, argv); // the staff is a QGraphicsScene: widgets need a QApplication
    kg::core::Status written = kg::widgets::exportStaff(*score, QString::fromLocal8Bit(argv[3]));
    if (ownRuntime)
        ::rmdir(runtime);
    if (!written) {
        std::cerr << written.error().format("error") << "\n";
        return kg::cli::kBadInput;
    }
    return kg::cli::kDone;
}

// kg_journal_child STEPS [SCORE.lnd]: the editor as the crash-recovery test drives it. Opens the
// sample (from its file), saves the score as SCORE.lnd when given, makes STEPS random edits,
// undoing and retitling now and then, prints after each step "step N <hash of the score>", then
// waits to be killed.

#include "mainwindow.h"
#include "randomedits.h"

#include "notation/lndfile.h"
#include "util/contenthash.h"

#include <QApplication>
#include <QThread>

#include <cstdio>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const int steps = argc > 1 ? std::atoi(argv[1]) : 50;
    kg::app::MainWindow window;
    if (!window.openBvh(QStringLiteral(KG_SOURCE_DIR "/resources/sample/kinetograph_sample.bvh")))
        return 1;
    if (argc > 2 && !window.saveScore(QString::fromLocal8Bit(argv[2])))
        return 1;
    std::mt19937 random(99);
    for (int step = 1; step <= steps;) {
        if (step % 7 == 0 && window.scoreDocument().undoStack().canUndo())
            window.scoreDocument().undoStack().undo();
        else if (step % 5 == 3) // the printed title: not an undo step, journalled all the same
            window.scoreDocument().setTitle(QStringLiteral("Take %1").arg(step));
        else if (!window.scoreDocument().edit({kg::test::randomEdit(window.score(), random)},
                                              QStringLiteral("edit")))
            continue;
        std::printf("step %d %s\n", step,
                    kg::core::contentHash(kg::core::scoreText(window.score())).c_str());
        std::fflush(stdout);
        ++step;
    }
    for (;;)
        QThread::sleep(1); // killed here (or anywhere before) by the test
}

// kinetograph [FILE.bvh|SCORE.lnd]: the editor. With no file it opens the bundled sample motion.

#include "mainwindow.h"
#include "widgets/skeletonpreview.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>

int main(int argc, char** argv) {
    QSurfaceFormat format;
    format.setDepthBufferSize(24);
    format.setSamples(
        0); // see skeletonpreview.h: multisampling doubled the start-up on software GL
    QSurfaceFormat::setDefaultFormat(format);
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Kinetograph"));
    QApplication::setOrganizationName(QStringLiteral("Kinetograph"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Editing motion capture through Labanotation"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QStringLiteral("A BVH file to open (default: the sample)"));
    // For the start-up benchmark (tests/bench/bench_editor.cpp): quit once the window is painted.
    const QCommandLineOption exitAfterPaint(QStringLiteral("exit-after-first-paint"),
                                            QStringLiteral("Quit once the window is painted"));
    parser.addOption(exitAfterPaint);
    parser.process(app);

    kg::app::MainWindow window;
    window.show();
    // After a crash: offer the edits the journal kept.
    const QStringList journals = window.recoverableJournals();
    bool recovered = false;
    if (!journals.isEmpty() && !parser.isSet(exitAfterPaint)) {
        const auto answer = QMessageBox::question(
            &window, QObject::tr("Recover edits"),
            QObject::tr("Kinetograph ended without closing the score it was editing. Recover "
                        "its edits?"),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        if (answer == QMessageBox::Yes)
            recovered = window.recoverJournal(journals.first());
        else
            for (const QString& journal : journals)
                QFile::remove(journal);
    }
    const QStringList files = parser.positionalArguments();
    if (!recovered && (files.isEmpty() || !window.openFile(files.first())))
        window.openSample();
    if (parser.isSet(exitAfterPaint)) {
        if (window.preview())
            QObject::connect(window.preview(), &QOpenGLWindow::frameSwapped, &app,
                             &QCoreApplication::quit, Qt::QueuedConnection);
        else
            QTimer::singleShot(0, &app, [&window] {
                window.repaint();
                QCoreApplication::quit();
            });
    }
    return app.exec();
}

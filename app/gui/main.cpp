// kinetograph [FILE.bvh]: the editor. With no file it opens the bundled sample motion.

#include "mainwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

int main(int argc, char** argv) {
    QSurfaceFormat format;
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Kinetograph"));
    QApplication::setOrganizationName(QStringLiteral("Kinetograph"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Editing motion capture through Labanotation"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QStringLiteral("A BVH file to open (default: the sample)"));
    parser.process(app);

    kg::app::MainWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty() || !window.openBvh(files.first()))
        window.openSample();
    return app.exec();
}

// kinetograph-render SCORE.lnd -o OUT.pdf|OUT.svg|OUT.png [options]: the score's pages (or its
// whole staff) drawn without a window. Started by `kinetograph-cli render` (which checks the
// arguments first, with the same parser), so that only this program loads Qt. Exit codes as
// kinetograph-cli's: 0 done, 1 wrong usage, 2 bad input.

#include "args.h"
#include "renderrequest.h"

#include "notation/lndfile.h"
#include "widgets/scoreprint.h"
#include "widgets/staffexport.h"

#include <QApplication>
#include <cstdlib>
#include <iostream>
#include <unistd.h>

namespace {

QPageSize::PageSizeId paperOf(const std::string& name) {
    if (name == "A3")
        return QPageSize::A3;
    if (name == "A5")
        return QPageSize::A5;
    if (name == "Letter")
        return QPageSize::Letter;
    if (name == "Legal")
        return QPageSize::Legal;
    return QPageSize::A4;
}

kg::widgets::PrintOptions printOptions(const kg::cli::RenderRequest& request) {
    kg::widgets::PrintOptions options;
    options.paper = paperOf(request.paper);
    options.landscape = request.landscape;
    options.scale = request.scale;
    options.barsPerStaff = request.barsPerStaff;
    options.stavesPerPage = request.stavesPerPage;
    options.title = QString::fromStdString(request.title);
    options.key = request.key;
    if (const char* date = std::getenv("KG_PRINT_DATE")) { // reproducible pages for tests
        const QDate given = QDate::fromString(QString::fromLocal8Bit(date), Qt::ISODate);
        if (given.isValid())
            options.date = given;
    }
    return options;
}

// The pages (or the staff) of the score as asked; the files written on standard output.
int render(const kg::cli::RenderRequest& request, const kg::core::Score& score) {
    const QString output = QString::fromStdString(request.output);
    if (request.staff) {
        if (kg::core::Status s = kg::widgets::exportStaff(score, output); !s) {
            std::cerr << s.error().format("error") << "\n";
            return kg::cli::kBadInput;
        }
        std::cout << request.output << "\n";
        return kg::cli::kDone;
    }
    kg::core::Result<QStringList> written =
        kg::widgets::exportPages(score, printOptions(request), output, request.dpi);
    if (!written) {
        std::cerr << written.error().format("error") << "\n";
        return kg::cli::kBadInput;
    }
    for (const QString& file : *written)
        std::cout << file.toStdString() << "\n";
    return kg::cli::kDone;
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    kg::cli::RenderStart start = kg::cli::parseRenderRequest(arguments);
    if (!start.request)
        return start.exitCode;
    kg::core::Result<kg::core::Score> score = kg::core::loadScoreFile(start.request->score);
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
    const int exitCode = render(*start.request, *score);
    if (ownRuntime)
        ::rmdir(runtime);
    return exitCode;
}

// Printing from the editor (docs/printing.md): File > Page Setup sets the title (kept in the
// score) and the layout, Export Pages writes them, Print Preview shows as many pages, and a
// printer gets the same pages.

#include "mainwindow.h"
#include "poppler.h"
#include "testsupport.h"

#include "notation/lndfile.h"
#include "widgets/printdialog.h"
#include "widgets/scoreprint.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPrintPreviewDialog>
#include <QPrintPreviewWidget>
#include <QPrinter>
#include <QSpinBox>
#include <QTest>
#include <QTimer>

#include <cstdlib>

using kg::app::MainWindow;

namespace {

QAction* printAction(MainWindow& window, const char* name) {
    auto* found = window.findChild<QAction*>(QString::fromLatin1(name));
    REQUIRE(found);
    return found;
}

// Runs `answer` on the first visible top-level widget of type T once it is up (the dialogs
// block in their own event loops).
template <class T> void whenShown(std::function<void(T*)> answer) {
    auto* poll = new QTimer;
    QObject::connect(poll, &QTimer::timeout, poll, [poll, answer] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* dialog = qobject_cast<T*>(top); dialog && dialog->isVisible()) {
                poll->deleteLater();
                answer(dialog);
                return;
            }
    });
    poll->start(50);
}

} // namespace

TEST_CASE("Page Setup, Export Pages, Print Preview and a printer give the same pages",
          "[gui][print]") {
    MainWindow window;
    REQUIRE(window.openSample());
    printAction(window, "pageSetupAction")->trigger();
    auto* setup = window.findChild<kg::widgets::PrintOptionsDialog*>();
    REQUIRE(setup);
    auto* title = setup->findChild<QLineEdit*>(QStringLiteral("title"));
    REQUIRE(title);
    CHECK(title->placeholderText() == QStringLiteral("kinetograph_sample"));
    title->clear();
    QTest::keyClicks(title, QStringLiteral("Sample "));
    title->insert(QStringLiteral("étude")); // QTest types ASCII only
    setup->findChild<QSpinBox*>(QStringLiteral("barsPerStaff"))->setValue(2);
    setup->findChild<QCheckBox*>(QStringLiteral("key"))->setChecked(true);
    // The summary counts the pages as they will be: 5 bars, 2 a staff, 2 staves a page.
    CHECK(setup->findChild<QLabel*>(QStringLiteral("summary"))->text() ==
          QStringLiteral("5 bars on 3 pages: 2 staves a page, 2 bars a staff"));
    setup->accept();
    CHECK(window.score().title == "Sample étude");
    CHECK(window.scoreDocument().isModified());
    CHECK(window.isWindowModified());
    const int pages = static_cast<int>(
        kg::widgets::layOutPages(window.score(), window.printOptions()).pages.size());
    CHECK(pages == 3); // two of staves, the key

    // Export Pages, through its file dialog.
    const std::string pdf = kg::test::tempPath(".pdf");
    whenShown<QFileDialog>([pdf](QFileDialog* dialog) {
        dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))
            ->setText(QString::fromStdString(pdf));
        QMetaObject::invokeMethod(dialog, "done", Qt::QueuedConnection,
                                  Q_ARG(int, QDialog::Accepted));
    });
    printAction(window, "exportPagesAction")->trigger();
    REQUIRE(std::filesystem::exists(pdf));
    CHECK(kg::test::pdfPages(pdf) == pages);
    const std::string text = kg::test::pdfText(pdf);
    CHECK(text.find("Sample étude") != std::string::npos);
    CHECK(text.find("page 3 of 3") != std::string::npos);
    std::filesystem::remove(pdf);

    // Print Preview shows as many pages.
    int previewed = -1;
    whenShown<QPrintPreviewDialog>([&previewed](QPrintPreviewDialog* dialog) {
        auto* widget = dialog->findChild<QPrintPreviewWidget*>();
        previewed = widget ? widget->pageCount() : -2;
        if (const char* folder = std::getenv("KG_SCREENSHOT_DIR")) { // docs/screenshots
            dialog->resize(1000, 760);
            QTest::qWait(300);
            dialog->grab().save(QString::fromLocal8Bit(folder) +
                                QStringLiteral("/print-preview.png"));
        }
        dialog->reject();
    });
    printAction(window, "printPreviewAction")->trigger();
    CHECK(previewed == pages);

    // A printer (here one that writes a PDF, landscape as its dialog could leave it) gets the
    // pages on its own paper: landscape holds the 5 bars otherwise.
    QPrinter printer(QPrinter::HighResolution);
    const std::string printed = kg::test::tempPath(".pdf");
    printer.setOutputFormat(QPrinter::PdfFormat);
    printer.setOutputFileName(QString::fromStdString(printed));
    printer.setPageOrientation(QPageLayout::Landscape);
    window.printPages(printer);
    const int landscapePages = static_cast<int>(
        kg::widgets::layOutPages(window.score(),
                                 kg::widgets::optionsForPrinter(printer, window.printOptions()))
            .pages.size());
    CHECK(kg::test::pdfPages(printed) == landscapePages);
    CHECK(kg::test::pdfText(printed).find("Sample étude") != std::string::npos);
    std::filesystem::remove(printed);

    // The title is the score's: saved with it, and the save leaves nothing modified.
    const std::string saved = kg::test::tempPath(".lnd");
    REQUIRE(window.saveScore(QString::fromStdString(saved)));
    CHECK_FALSE(window.isWindowModified());
    CHECK(kg::core::loadScoreFile(saved).value().title == "Sample étude");
    std::filesystem::remove(saved);
}

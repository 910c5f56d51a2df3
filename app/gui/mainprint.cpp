// The main window's printing: File > Page Setup, Print Preview, Print and Export Pages, all
// drawn by widgets/scoreprint (docs/printing.md), so that paper, preview and files agree.

#include "mainwindow.h"

#include "widgets/printdialog.h"
#include "widgets/scoreprint.h"

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QPrintDialog>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QStatusBar>

namespace kg::app {

void MainWindow::createPrintActions(QMenu* file) {
    file->addAction(tr("Page Set&up..."), this, &MainWindow::openPageSetup)
        ->setObjectName(QStringLiteral("pageSetupAction"));
    file->addAction(tr("Print Pre&view..."), this, &MainWindow::openPrintPreview)
        ->setObjectName(QStringLiteral("printPreviewAction"));
    QAction* print = file->addAction(tr("&Print..."), this, &MainWindow::openPrintDialog);
    print->setObjectName(QStringLiteral("printAction"));
    print->setShortcut(QKeySequence::Print);
    addFileAction(file, tr("Export &Pages as PDF, SVG or PNG..."), FileDialog::Save,
                  tr("PDF (*.pdf);;SVG, a file per page (*.svg);;PNG, a file per page (*.png)"),
                  [this](const QString& path) { exportPages(path); })
        ->setObjectName(QStringLiteral("exportPagesAction"));
}

void MainWindow::openPageSetup() {
    if (!m_scoreDocument.hasScore())
        return;
    auto* dialog = new widgets::PrintOptionsDialog(score(), m_printOptions, m_printDpi, this);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        widgets::PrintOptions options = dialog->options();
        // The title belongs to the score (saved with it); the rest to this window's printing.
        m_scoreDocument.setTitle(options.title);
        options.title.clear();
        m_printOptions = options;
        m_printDpi = dialog->dpi();
    });
    connect(dialog, &QDialog::finished, dialog, &QObject::deleteLater);
    dialog->open();
}

bool MainWindow::exportPages(const QString& path) {
    if (!m_scoreDocument.hasScore())
        return false;
    core::Result<QStringList> written =
        widgets::exportPages(score(), m_printOptions, path, m_printDpi);
    if (!written) {
        showError(tr("Cannot export the pages"), QString::fromStdString(written.error().format()));
        return false;
    }
    statusBar()->showMessage(
        tr("Wrote %n page file(s)", nullptr, static_cast<int>(written->size())), 4000);
    return true;
}

void MainWindow::printPages(QPrinter& printer) {
    // The printer's paper and orientation as its dialog left them; the rest as set up.
    const widgets::ScorePrinter pages(score(), widgets::optionsForPrinter(printer, m_printOptions));
    if (core::Status s = pages.paintAll(printer); !s)
        showError(tr("Cannot print"), QString::fromStdString(s.error().format()));
}

namespace {

// A printer set to the options' paper and orientation, without margins (the layout has its own).
void prepare(QPrinter& printer, const widgets::PrintOptions& options) {
    printer.setPageSize(QPageSize(options.paper));
    printer.setPageOrientation(options.landscape ? QPageLayout::Landscape : QPageLayout::Portrait);
    printer.setFullPage(true);
}

} // namespace

void MainWindow::openPrintPreview() {
    if (!m_scoreDocument.hasScore())
        return;
    QPrinter printer(QPrinter::HighResolution);
    prepare(printer, m_printOptions);
    QPrintPreviewDialog preview(&printer, this);
    preview.setObjectName(QStringLiteral("printPreview"));
    connect(&preview, &QPrintPreviewDialog::paintRequested, this,
            [this](QPrinter* target) { printPages(*target); });
    preview.exec();
}

void MainWindow::openPrintDialog() {
    if (!m_scoreDocument.hasScore())
        return;
    QPrinter printer(QPrinter::HighResolution);
    prepare(printer, m_printOptions);
    QPrintDialog dialog(&printer, this);
    dialog.setObjectName(QStringLiteral("printDialog"));
    if (dialog.exec() == QDialog::Accepted)
        printPages(printer);
}

} // namespace kg::app

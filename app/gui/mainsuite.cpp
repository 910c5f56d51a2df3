// File > Import / Export LabanotationSuite Score: that suite's JSON scores (docs/capture.md).

#include "mainwindow.h"

#include "notation/suitescore.h"
#include "util/atomicfile.h"

#include <QFileInfo>
#include <QStatusBar>

namespace kg::app {

bool MainWindow::importSuiteScore(const QString& path) {
    if (!m_scoreDocument.hasScore())
        return false;
    core::Result<core::SuiteScore> suite = core::readSuiteScoreFile(path.toStdString());
    if (!suite) {
        showError(tr("Cannot import %1").arg(QFileInfo(path).fileName()),
                  QString::fromStdString(suite.error().format()));
        return false;
    }
    std::vector<core::ColumnKey> missing;
    std::vector<core::Edit> edits = core::suiteEdits(*suite, score(), missing);
    if (edits.empty() || !m_scoreDocument.edit(std::move(edits), tr("Import suite score"))) {
        showError(tr("Cannot import %1").arg(QFileInfo(path).fileName()),
                  tr("The score has none of the suite's columns (head and arms) mapped."));
        return false;
    }
    QString message = tr("Imported %1").arg(QFileInfo(path).fileName());
    if (!missing.empty())
        message += tr(" (%n of its columns not mapped here, left out)", "", int(missing.size()));
    statusBar()->showMessage(message, 6000);
    return true;
}

bool MainWindow::exportSuiteScore(const QString& path) {
    if (!m_scoreDocument.hasScore())
        return false;
    const std::string name = QFileInfo(path).completeBaseName().toStdString();
    if (core::Status written =
            core::writeFileAtomically(path.toStdString(), core::suiteScoreText(score(), name));
        !written) {
        showError(tr("Cannot export the score"), QString::fromStdString(written.error().format()));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

} // namespace kg::app

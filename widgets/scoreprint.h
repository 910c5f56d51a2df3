#pragma once
// The score on printed pages (docs/printing.md): each page of printlayout's layout drawn with the
// staff's own scene and painter, the title block, bar numbers, time signatures, column labels,
// page numbers and the key page. One drawing for PDF, SVG, PNG, the printer and the print
// preview, so that they all agree. Needs a Q(Gui)Application; no window.

#include "util/result.h"
#include "widgets/printlayout.h"

#include <QStringList>

#include <memory>

class QPagedPaintDevice;
class QPainter;
class QPrinter;

namespace kg::widgets {

class StaffScene;

class ScorePrinter {
public:
    // `score` is not owned and must outlive the printer.
    ScorePrinter(const core::Score& score, const PrintOptions& options);
    ~ScorePrinter();

    const PageLayout& layout() const { return m_layout; }
    int pageCount() const { return static_cast<int>(m_layout.pages.size()); }
    // Draws page `index` (from 0). The painter's coordinates must be points from the page's
    // top-left corner; the page is white where nothing is drawn.
    void paintPage(QPainter& painter, int index) const;
    // Every page on a paged device (a PDF writer, a printer), set to the options' paper.
    core::Status paintAll(QPagedPaintDevice& device) const;

private:
    void paintTitleBlock(QPainter& painter) const;
    void paintRunningHead(QPainter& painter) const;
    void paintPageNumber(QPainter& painter, int index) const;
    void paintStaff(QPainter& painter, const PrintedStaff& staff) const;
    void paintStaffText(QPainter& painter, const PrintedStaff& staff) const; // numbers, meter
    void paintLabels(QPainter& painter, const PrintedStaff& staff) const;
    void paintKey(QPainter& painter, const PrintedPage& page) const;

    const core::Score& m_score;
    PrintOptions m_options;
    PageLayout m_layout;
    std::unique_ptr<StaffScene> m_scene;
};

// Writes the pages to `path` by its extension: .pdf one file of every page (vector, fonts
// embedded); .svg and .png one file per page, PATH-1.svg, PATH-2.svg, ... (`dpi` for PNG).
// Returns the files written; fails naming the path.
core::Result<QStringList> exportPages(const core::Score& score, const PrintOptions& options,
                                      const QString& path, int dpi = 150);

// The options for printing on `printer` as its dialog left it: its paper and orientation.
PrintOptions optionsForPrinter(const QPrinter& printer, PrintOptions options);

} // namespace kg::widgets

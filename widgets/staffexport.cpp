#include "widgets/staffexport.h"

#include "widgets/staffscene.h"

#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

#include <algorithm>

namespace kg::widgets {
namespace {

core::Error failure(const QString& path, const QString& why) {
    return core::Error{
        .code = core::ErrorCode::Io, .message = why.toStdString(), .file = path.toStdString()};
}

} // namespace

core::Status exportStaff(const core::Score& score, const QString& path) {
    StaffScene scene;
    scene.setScore(&score);
    scene.setPlayheadTick(-1000000); // keep the playhead out of the picture
    const QRectF source = scene.sceneRect();
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("png")) {
        QImage image(source.size().toSize() * 2, QImage::Format_ARGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        scene.render(&painter, QRectF(QPointF(0, 0), image.size()), source);
        painter.end();
        if (!image.save(path))
            return failure(path, QStringLiteral("cannot write the PNG file"));
        return core::Done{};
    }
    if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(source.size().toSize());
        svg.setViewBox(QRectF(QPointF(0, 0), source.size()));
        svg.setTitle(QStringLiteral("Labanotation score"));
        QPainter painter;
        if (!painter.begin(&svg))
            return failure(path, QStringLiteral("cannot write the SVG file"));
        scene.render(&painter, QRectF(QPointF(0, 0), source.size()), source);
        painter.end();
        return core::Done{};
    }
    if (suffix == QLatin1String("pdf")) {
        QPdfWriter pdf(path);
        pdf.setResolution(300);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        QPainter painter;
        if (!painter.begin(&pdf))
            return failure(path, QStringLiteral("cannot write the PDF file"));
        // One staff per page, as tall as the page allows, split over pages when longer.
        const QRectF page = painter.viewport();
        const double scale = page.width() / source.width();
        const double sliceHeight = page.height() / scale;
        for (double top = source.bottom() - sliceHeight;; top -= sliceHeight) {
            const QRectF slice(source.left(), std::max(top, source.top()), source.width(),
                               sliceHeight);
            scene.render(&painter,
                         QRectF(page.left(), page.top(), page.width(), slice.height() * scale),
                         slice);
            if (top <= source.top())
                break;
            pdf.newPage();
        }
        painter.end();
        return core::Done{};
    }
    return failure(path, QStringLiteral("unknown format: use .svg, .pdf or .png"));
}

} // namespace kg::widgets

#pragma once
// Golden images: a picture compared with the reviewed one in tests/data/golden.

#include "testsupport.h"

#include <QImage>
#include <cstdlib>
#include <string>

// Pixels that differ by more than a little in any channel (antialiasing may shift a shade).
inline double differingShare(const QImage& a, const QImage& b) {
    long differing = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            if (std::abs(qRed(p) - qRed(q)) > 40 || std::abs(qGreen(p) - qGreen(q)) > 40 ||
                std::abs(qBlue(p) - qBlue(q)) > 40)
                ++differing;
        }
    return static_cast<double>(differing) / (a.width() * a.height());
}

// Compares `image` with the reviewed image tests/data/golden/NAME (KG_WRITE_GOLDEN=1 rewrites
// it for review); at most `share` of the pixels may differ.
inline void checkGolden(const QImage& image, const char* name, double share) {
    const QString golden =
        QString::fromStdString(kg::test::dataPath(std::string("golden/") + name));
    if (std::getenv("KG_WRITE_GOLDEN"))
        image.save(golden);
    QImage reviewed(golden);
    REQUIRE_FALSE(reviewed.isNull());
    reviewed = reviewed.convertToFormat(image.format());
    REQUIRE(reviewed.size() == image.size());
    CHECK(differingShare(image, reviewed) < share);
}

// The score in print (docs/printing.md): the layout keeps whole bars and every bar once, follows
// the paper, orientation and scale; the PDF parsed back by poppler's pdftotext and pdffonts has
// its pages, title block, bar numbers and embedded fonts; two pages each of the sample and of a
// longer real capture match reviewed images.

#include "golden.h"
#include "poppler.h"
#include "synthesisfixture.h"
#include "testsupport.h"

#include "notation/lndfile.h"
#include "widgets/scoreprint.h"

#include <QImage>
#include <QPainter>
#include <QRegularExpression>

#include <cstdlib>
#include <iterator>
#include <map>
#include <sstream>

using kg::widgets::PrintOptions;

namespace {

kg::core::Score sampleScore() {
    return kg::core::loadScoreFile(kg::test::dataPath("golden/kinetograph_sample.lnd")).value();
}

// The sample and, where the shared files are, a longer real capture (CMU's ladder, 19 bars).
std::vector<std::pair<std::string, kg::core::Score>> scores() {
    std::vector<std::pair<std::string, kg::core::Score>> out{{"sample", sampleScore()}};
    const std::string ladder = kg::test::sharedPath("bvh/cmu31_01_03_ladder_large.bvh");
    if (!ladder.empty())
        out.emplace_back("CMU ladder", kg::test::Fixture(ladder).notation);
    return out;
}

struct Word {
    double xMin, yMin, xMax, yMax;
    std::string text;
    int page;
};

// The words of a PDF with their boxes in points, by pdftotext -bbox.
std::vector<Word> pdfWords(const std::string& pdf) {
    const std::string html = kg::test::runPoppler("pdftotext -bbox '" + pdf + "' -");
    static const QRegularExpression page(QStringLiteral("<page "));
    static const QRegularExpression word(
        QStringLiteral("<word xMin=\"([0-9.]+)\" yMin=\"([0-9.]+)\" xMax=\"([0-9.]+)\" "
                       "yMax=\"([0-9.]+)\">([^<]*)</word>"));
    std::vector<Word> words;
    int pageIndex = -1;
    const QString text = QString::fromStdString(html);
    qsizetype at = 0;
    while (true) {
        const QRegularExpressionMatch nextWord = word.match(text, at);
        const QRegularExpressionMatch nextPage = page.match(text, at);
        if (nextPage.hasMatch() &&
            (!nextWord.hasMatch() || nextPage.capturedStart() < nextWord.capturedStart())) {
            ++pageIndex;
            at = nextPage.capturedEnd();
            continue;
        }
        if (!nextWord.hasMatch())
            break;
        words.push_back({nextWord.captured(1).toDouble(), nextWord.captured(2).toDouble(),
                         nextWord.captured(3).toDouble(), nextWord.captured(4).toDouble(),
                         nextWord.captured(5).toStdString(), pageIndex});
        at = nextWord.capturedEnd();
    }
    return words;
}

bool isNumber(const std::string& text) {
    return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
}

} // namespace

TEST_CASE("pages hold whole bars, every bar once, staves inside the paper", "[print]") {
    for (const auto& [name, score] : scores()) {
        const int bars = kg::widgets::barCount(score);
        const std::int64_t bar = kg::core::kTicksPerBeat * score.settings.beatsPerBar;
        for (QPageSize::PageSizeId paper : {QPageSize::A4, QPageSize::Letter, QPageSize::A3})
            for (bool landscape : {false, true})
                for (double scale : {0.5, 1.0, 2.0})
                    for (auto [set, across] : {std::pair{0, 0}, {1, 0}, {3, 4}, {8, 0}, {0, 1}}) {
                        INFO(name << " paper " << paper << " landscape " << landscape << " scale "
                                  << scale << " bars per staff " << set << " staves " << across);
                        const kg::widgets::PageLayout layout =
                            kg::widgets::layOutPages(score, {.paper = paper,
                                                             .landscape = landscape,
                                                             .scale = scale,
                                                             .barsPerStaff = set});
                        CHECK((layout.page.width() > layout.page.height()) == landscape);
                        int next = 0;
                        for (std::size_t p = 0; p < layout.pages.size(); ++p) {
                            const kg::widgets::PrintedPage& page = layout.pages[p];
                            CHECK(page.staves.size() <= std::size_t(layout.stavesPerPage));
                            if (p + 1 < layout.pages.size() && !layout.pages[p + 1].key)
                                CHECK(page.staves.size() == std::size_t(layout.stavesPerPage));
                            for (const kg::widgets::PrintedStaff& staff : page.staves) {
                                CHECK(staff.firstBar == next); // in order, none twice or left out
                                CHECK(staff.startTick == staff.firstBar * bar); // whole bars
                                CHECK(staff.endTick ==
                                      std::min(score.endTick(), staff.endBar * bar));
                                if (set > 0 && staff.endBar < bars)
                                    CHECK(staff.endBar - staff.firstBar == set);
                                // The staff and its bar numbers inside the margins, its top
                                // under the title block on the first page.
                                CHECK(staff.left - 30 * layout.pointsPerUnit >= layout.margin - 1);
                                CHECK(staff.left + layout.staffWidth <=
                                      layout.page.width() - layout.margin + 1);
                                const double top = staff.startY - (staff.endBar - staff.firstBar) *
                                                                      score.settings.beatsPerBar *
                                                                      layout.unitsPerBeat *
                                                                      layout.pointsPerUnit;
                                CHECK(top >= layout.margin + (p == 0 ? layout.titleHeight : 0) - 1);
                                CHECK(staff.startY + layout.footHeight <=
                                      layout.page.height() - layout.margin + 1);
                                next = staff.endBar;
                            }
                        }
                        CHECK(next == bars);
                    }
    }
}

TEST_CASE("the paper, orientation and scale decide staves a page and bars a staff", "[print]") {
    const kg::core::Score score = sampleScore();
    const auto layout = [&](PrintOptions options) {
        return kg::widgets::layOutPages(score, options);
    };
    const kg::widgets::PageLayout portrait = layout({});
    const kg::widgets::PageLayout landscape = layout({.landscape = true});
    CHECK(portrait.stavesPerPage == 2);
    CHECK(landscape.stavesPerPage > portrait.stavesPerPage - 1);
    CHECK(landscape.barsPerStaff < portrait.barsPerStaff);
    CHECK(layout({.paper = QPageSize::A3}).barsPerStaff > portrait.barsPerStaff);
    CHECK(layout({.paper = QPageSize::A3, .landscape = true}).stavesPerPage >
          landscape.stavesPerPage);
    // A larger scale: fewer bars and staves a page, so more pages.
    const kg::widgets::PageLayout large = layout({.scale = 2});
    CHECK(large.stavesPerPage == 1);
    CHECK(large.barsPerStaff < portrait.barsPerStaff);
    CHECK(large.pages.size() == 3); // the sample's 5 bars, 2 a staff on the first page
    CHECK(layout({.key = true}).pages.size() == portrait.pages.size() + 1);
    CHECK(layout({.key = true}).pages.back().key);
}

TEST_CASE("the PDF has its pages, title block, every bar number once and its fonts embedded",
          "[print]") {
    for (const auto& [name, score] : scores()) {
        INFO(name);
        const PrintOptions options{
            .title = QStringLiteral("Ladder étude"), .key = true, .date = QDate(2026, 12, 18)};
        const std::string pdf = kg::test::tempPath(".pdf");
        REQUIRE(kg::widgets::exportPages(score, options, QString::fromStdString(pdf)));
        const kg::widgets::PageLayout layout = kg::widgets::layOutPages(score, options);
        const int pages = static_cast<int>(layout.pages.size());
        CHECK(kg::test::pdfPages(pdf) == pages);
        const std::string text = kg::test::pdfText(pdf);
        for (int p = 1; p <= pages; ++p)
            CHECK(text.find("page " + std::to_string(p) + " of " + std::to_string(pages)) !=
                  std::string::npos);
        CHECK(text.find("page " + std::to_string(pages + 1) + " of") == std::string::npos);
        const std::string source = std::filesystem::path(score.source.path).filename().string();
        for (const std::string& expected :
             {std::string("Ladder étude"), source, std::string("120 fps"),
              std::string("60 frames per beat (120 beats a minute)"),
              std::string("4 beats per bar"), std::string("printed 2026-12-18"),
              std::to_string(layout.bars) + " bars", std::string("Key: the symbols of this score")})
            CHECK(text.find(expected) != std::string::npos);
        // Bar numbers: the numbers in the band left of a staff, above its first bar line.
        std::map<int, int> seen;
        for (const Word& w : pdfWords(pdf)) {
            if (!isNumber(w.text) || w.page < 0 || w.page >= pages)
                continue;
            for (const kg::widgets::PrintedStaff& staff : layout.pages[w.page].staves)
                if (w.xMax <= staff.left + 1 && w.xMin >= staff.left - 30 * layout.pointsPerUnit &&
                    w.yMax <= staff.startY + 1)
                    ++seen[std::stoi(w.text)];
        }
        CHECK(static_cast<int>(seen.size()) == layout.bars);
        for (int b = 1; b <= layout.bars; ++b) {
            INFO("bar " << b);
            CHECK(seen[b] == 1);
        }
        // Every font embedded (the lines after pdffonts' two of heading).
        const std::string fonts = kg::test::runPoppler("pdffonts '" + pdf + "'");
        std::istringstream lines(fonts);
        std::string line;
        int row = 0, embedded = 0;
        while (std::getline(lines, line))
            if (++row > 2 && !line.empty()) {
                std::istringstream words(line);
                std::vector<std::string> columns{std::istream_iterator<std::string>(words), {}};
                REQUIRE(columns.size() >= 6);
                CHECK(columns[columns.size() - 5] == "yes");
                ++embedded;
            }
        CHECK(embedded >= 1);
        std::filesystem::remove(pdf);
    }
}

TEST_CASE("printed pages of the sample and of a real capture match the reviewed images",
          "[print][golden]") {
    // The sample at twice the scale (three pages) and CMU's ladder in landscape (three pages):
    // the first page and the second, at 50 dpi.
    const std::vector<std::tuple<std::string, PrintOptions, const char*>> cases{
        {"sample", {.scale = 2, .date = QDate(2026, 12, 18)}, "print-sample"},
        {"CMU ladder", {.landscape = true, .date = QDate(2026, 12, 18)}, "print-ladder"}};
    for (const auto& [name, score] : scores())
        for (const auto& [which, options, golden] : cases) {
            if (which != name)
                continue;
            const std::string base = kg::test::tempPath("");
            kg::core::Result<QStringList> pages =
                kg::widgets::exportPages(score, options, QString::fromStdString(base + ".png"), 50);
            REQUIRE(pages);
            REQUIRE(pages->size() == 3);
            for (int page : {1, 2})
                checkGolden(QImage(pages->at(page - 1)).convertToFormat(QImage::Format_RGB32),
                            (std::string(golden) + "-" + std::to_string(page) + ".png").c_str(),
                            0.01);
            for (const QString& file : *pages)
                std::filesystem::remove(file.toStdString());
        }
}

TEST_CASE("pages that cannot be written say which file, and write nothing else", "[print]") {
    const kg::core::Score score = sampleScore();
    kg::core::Result<QStringList> unknown =
        kg::widgets::exportPages(score, {}, QStringLiteral("/tmp/pages.txt"));
    REQUIRE_FALSE(unknown);
    CHECK(unknown.error().message == "unknown format: use .pdf, .svg or .png");
    for (const char* file : {"/nonexistent-folder/pages.pdf", "/nonexistent-folder/pages.png",
                             "/nonexistent-folder/pages.svg"}) {
        INFO(file);
        kg::core::Result<QStringList> failed =
            kg::widgets::exportPages(score, {}, QString::fromUtf8(file));
        REQUIRE_FALSE(failed);
        CHECK(failed.error().file.rfind("/nonexistent-folder/pages", 0) == 0);
    }
}

TEST_CASE("a key longer than a page goes on over more pages, every symbol once", "[print]") {
    // The sample with 128 turns across both support columns, every amount both ways: more
    // entries than a key page holds.
    kg::core::Score score = sampleScore();
    kg::core::ScoreColumn* both =
        score.column({kg::core::Side::Centre, kg::core::BodyPart::Support});
    REQUIRE(both);
    both->symbols.clear();
    for (int i = 0; i < 128; ++i)
        both->symbols.push_back({.id = score.nextId++,
                                 .start = i * 60,
                                 .duration = 60,
                                 .value = kg::core::SymbolValue::turn(1 + i % 64, i < 64)});
    REQUIRE(score.endTick() >= 128 * 60);
    const std::vector<kg::widgets::KeyEntry> entries = kg::widgets::keyEntries(score);
    REQUIRE(entries.size() > std::size_t(kg::widgets::keyEntriesPerPage(QSizeF(595, 842))));
    const kg::widgets::PageLayout layout =
        kg::widgets::layOutPages(score, {.key = true, .date = QDate(2026, 12, 18)});
    std::size_t next = 0;
    int keyPages = 0;
    for (const kg::widgets::PrintedPage& page : layout.pages)
        if (page.key) {
            CHECK(page.keyFirst == next);
            CHECK(page.keyEnd > page.keyFirst);
            next = page.keyEnd;
            ++keyPages;
        }
    CHECK(next == entries.size());
    CHECK(keyPages >= 2);
    // On paper: the first turn's entry and the last one's, each once.
    const std::string pdf = kg::test::tempPath(".pdf");
    REQUIRE(kg::widgets::exportPages(score, {.key = true}, QString::fromStdString(pdf)));
    const std::string text = kg::test::pdfText(pdf);
    for (const char* entry : {"turn clockwise 1/8", "turn counter-clockwise 8"}) {
        INFO(entry);
        const std::size_t at = text.find(entry);
        CHECK(at != std::string::npos);
        CHECK(text.find(std::string(entry) + " ", at + 1) == std::string::npos);
    }
    std::filesystem::remove(pdf);
}

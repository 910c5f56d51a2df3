#pragma once
// Poppler's command-line tools (pdftotext, pdfinfo, pdffonts: poppler-utils, which
// tools/install-packages test installs) for reading back the PDFs the tests write.

#include "testsupport.h"

#include <cstdlib>
#include <filesystem>
#include <string>

namespace kg::test {

// Runs `command` and gives its standard output; fails the test when it cannot run.
inline std::string runPoppler(const std::string& command) {
    const std::string out = tempPath(".txt");
    const int status = std::system((command + " > '" + out + "' 2>/dev/null").c_str());
    std::string text = slurp(out);
    std::filesystem::remove(out);
    if (status != 0)
        FAIL("could not run: " << command << " (poppler-utils: tools/install-packages test)");
    return text;
}

// The text of a PDF, laid out as on its pages.
inline std::string pdfText(const std::string& pdf) {
    return runPoppler("pdftotext -layout '" + pdf + "' -");
}

// The page count pdfinfo reads; -1 when it says none.
inline int pdfPages(const std::string& pdf) {
    const std::string info = runPoppler("pdfinfo '" + pdf + "'");
    const std::size_t at = info.find("Pages:");
    return at == std::string::npos ? -1 : std::atoi(info.c_str() + at + 6);
}

} // namespace kg::test

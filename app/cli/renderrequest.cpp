#include "renderrequest.h"

#include <charconv>
#include <iostream>
#include <tuple>

namespace kg::cli {

const char* const kRenderHelp =
    R"(usage: kinetograph-cli render SCORE.lnd -o OUT.pdf|OUT.svg|OUT.png [options]

Lays the score out on pages as a notator prints it (docs/printing.md): staves side by side, each
read bottom to top, whole bars only, a title block on the first page and "page N of M" on every
page. OUT.pdf holds every page; OUT.svg and OUT.png are written one file per page, OUT-1.svg,
OUT-2.svg, ... (the files written are listed). Needs no display.

  --paper A4|A3|A5|Letter|Legal   the paper (A4)
  --landscape                     turn the paper (more staves a page, fewer bars a staff)
  --scale S                       the size of the staff (1: a beat 10 mm tall)
  --bars-per-staff N              exactly N bars a staff, the time axis fitted to the page
  --staves-per-page N             exactly N staves across a page, the staff shrunk to fit
  --title T                       the title printed (else the score's, else its file's name)
  --key                           a last page with every symbol the score uses, in words
  --dpi N                         the resolution of PNG pages (150)
  --staff                         the whole staff as one picture, as the editor shows it
)";

namespace {

std::optional<double> parseScale(const std::string& text) {
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !(value >= 0.2 && value <= 5)) {
        std::cerr << "kinetograph-cli render: --scale needs a number from 0.2 to 5, not '" << text
                  << "'\n";
        return std::nullopt;
    }
    return value;
}

bool knownPaper(const std::string& paper) {
    for (const char* known : {"A4", "A3", "A5", "Letter", "Legal"})
        if (paper == known)
            return true;
    std::cerr << "kinetograph-cli render: --paper takes A4, A3, A5, Letter or Legal, not '" << paper
              << "'\n";
    return false;
}

} // namespace

RenderStart parseRenderRequest(const std::vector<std::string>& argv) {
    const OptionSpec spec{
        {"-o", "--paper", "--scale", "--bars-per-staff", "--staves-per-page", "--title", "--dpi"},
        {"--landscape", "--key", "--staff"}};
    Start start = startCommand(argv, spec, "render", kRenderHelp, 1, true);
    if (!start.args)
        return {std::nullopt, start.exitCode};
    const Args& args = *start.args;
    RenderRequest request{.score = args.positionals[0], .output = *args.value("-o")};
    request.landscape = args.has("--landscape");
    request.key = args.has("--key");
    request.staff = args.has("--staff");
    request.title = args.value("--title").value_or("");
    request.paper = args.value("--paper").value_or("A4");
    if (!knownPaper(request.paper))
        return {std::nullopt, kUsage};
    if (auto text = args.value("--scale")) {
        std::optional<double> scale = parseScale(*text);
        if (!scale)
            return {std::nullopt, kUsage};
        request.scale = *scale;
    }
    for (auto [option, low, high, into] :
         {std::tuple{"--bars-per-staff", 1, 64, &request.barsPerStaff},
          std::tuple{"--staves-per-page", 1, 16, &request.stavesPerPage},
          std::tuple{"--dpi", 30, 1200, &request.dpi}}) {
        const std::optional<std::string> text = args.value(option);
        if (!text)
            continue;
        const std::optional<long long> count = parseCount(*text, option, low);
        if (count && *count > high)
            std::cerr << "kinetograph-cli render: " << option << " takes at most " << high << "\n";
        if (!count || *count > high)
            return {std::nullopt, kUsage};
        *into = static_cast<int>(*count);
    }
    return {request, kDone};
}

} // namespace kg::cli

#pragma once
// What `kinetograph-cli render` is asked for, checked once: kinetograph-cli checks it before
// handing over to kinetograph-render, which reads it again from the same arguments. No Qt here.

#include "args.h"

#include <optional>
#include <string>

namespace kg::cli {

struct RenderRequest {
    std::string score;
    std::string output;
    std::string paper = "A4"; // A4, A3, A5, Letter or Legal
    bool landscape = false;
    double scale = 1.0;
    int barsPerStaff = 0;  // 0: as many as fit
    int stavesPerPage = 0; // 0: as many as fit
    std::string title;     // empty: the score's
    int dpi = 150;         // PNG pages
    bool key = false;      // a key page of the symbols used
    bool staff = false;    // the one long staff as on screen, not pages
};

extern const char* const kRenderHelp;

// The request of `argv` (the arguments after "render"), or the exit code to return at once
// (help printed: 0; a wrong option: 1, its reason printed).
struct RenderStart {
    std::optional<RenderRequest> request;
    int exitCode = kDone;
};
RenderStart parseRenderRequest(const std::vector<std::string>& argv);

} // namespace kg::cli

#pragma once
// The staff of a score written as SVG, PDF or PNG (chosen by the file's extension), drawn by the
// same scene and painter as the screen. Needs a Q(Gui)Application; no window.

#include "notation/score.h"
#include "util/result.h"

#include <QString>

namespace kg::widgets {

// Writes the staff of `score` to `path` (.svg, .pdf or .png). Fails naming the path when the
// extension is unknown or the file cannot be written.
core::Status exportStaff(const core::Score& score, const QString& path);

} // namespace kg::widgets

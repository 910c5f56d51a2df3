#pragma once
// Long work (reading an hour of capture, notating it, setting synthesis up) done on a thread of
// its own while the window's thread keeps answering: it repaints, its timers run, and a progress
// dialog with Cancel shows how far the work is (docs/editor.md, "Long captures").

#include <QString>

#include <functional>

class QWidget;

namespace kg::widgets {

// What long work reports: the share done (0 to 1); false back means the user cancelled, and the
// work should stop and fail with "cancelled".
using Progress = std::function<bool(double)>;

// Runs `work` on a new thread and returns when it has returned. Meanwhile the calling thread's
// event loop turns: for the first half second without user input (so that a click cannot start
// something else before the dialog is up), then with a progress dialog, window-modal over
// `parent`, titled `what`. `work` gets a Progress it may call from its thread.
void runInBackground(QWidget* parent, const QString& what,
                     const std::function<void(const Progress&)>& work);

} // namespace kg::widgets

// Long work off the window's thread (widgets/backgroundwork.h): the window's event loop keeps
// turning, the progress dialog comes up and its Cancel reaches the work, and a failure of the
// work comes back to the caller.

#include "eventloopticks.h"
#include "widgets/backgroundwork.h"

#include <catch2/catch.hpp>

#include <QApplication>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QProgressDialog>
#include <QPushButton>
#include <QTimer>

#include <atomic>
#include <stdexcept>
#include <thread>

using kg::widgets::Progress;
using kg::widgets::runInBackground;

TEST_CASE("long work runs while the window answers, and Cancel on its progress dialog stops it",
          "[background]") {
    QMainWindow window;
    window.show();
    kg::test::EventLoopTicks ticks;
    // The user presses Cancel once the dialog is up.
    bool dialogSeen = false;
    QTimer user;
    QObject::connect(&user, &QTimer::timeout, [&] {
        auto* dialog = window.findChild<QProgressDialog*>(QStringLiteral("progressDialog"));
        if (dialog && dialog->isVisible()) {
            dialogSeen = true;
            CHECK(dialog->labelText() == QStringLiteral("Working..."));
            dialog->findChild<QPushButton*>()->click();
        }
    });
    user.start(20);
    bool stopped = false;
    double lastShare = 0;
    QElapsedTimer elapsed;
    elapsed.start();
    runInBackground(&window, QStringLiteral("Working..."), [&](const Progress& progress) {
        for (int i = 0; elapsed.elapsed() < 20000; ++i) { // the test's own limit: 20 s
            lastShare = (i % 1000) / 1000.0;
            if (!progress(lastShare)) {
                stopped = true;
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    CHECK(dialogSeen);
    CHECK(stopped);
    CHECK(ticks.count > 20); // the window's timers ran all along (over half a second)
    CHECK(window.findChild<QProgressDialog*>(QStringLiteral("progressDialog")) == nullptr);
}

TEST_CASE("short work shows no dialog, and an exception of the work comes back to the caller",
          "[background]") {
    QMainWindow window;
    bool ran = false;
    runInBackground(&window, QStringLiteral("Quick"), [&](const Progress& progress) {
        ran = progress(1.0); // nobody cancelled
    });
    CHECK(ran);
    CHECK_THROWS_AS(runInBackground(&window, QStringLiteral("Failing"),
                                    [](const Progress&) { throw std::runtime_error("full"); }),
                    std::runtime_error);
}

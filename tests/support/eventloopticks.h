#pragma once
// Counts the turns of the event loop while it lives (a 5 ms timer's ticks): long work done on
// the window's own thread would leave it at zero.

#include <QObject>
#include <QTimer>

namespace kg::test {

struct EventLoopTicks {
    int count = 0;
    QTimer timer;
    EventLoopTicks() {
        QObject::connect(&timer, &QTimer::timeout, [this] { ++count; });
        timer.start(5);
    }
};

} // namespace kg::test

#include "widgets/backgroundwork.h"

#include <QEventLoop>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>

namespace kg::widgets {

void runInBackground(QWidget* parent, const QString& what,
                     const std::function<void(const Progress&)>& work) {
    std::atomic<int> permille{0};
    std::atomic<bool> cancelled{false};
    std::atomic<bool> done{false};
    std::exception_ptr failure;
    QEventLoop loop;
    const Progress progress = [&](double share) {
        permille.store(static_cast<int>(std::clamp(share, 0.0, 1.0) * 1000.0));
        return !cancelled.load();
    };
    std::unique_ptr<QThread> thread(QThread::create([&] {
        try {
            work(progress);
        } catch (...) { // given back to the caller's thread, as if the work had run there
            failure = std::current_exception();
        }
        // `done` first: a loop that sees it false is sure to get the quit below.
        done.store(true);
        QMetaObject::invokeMethod(&loop, &QEventLoop::quit, Qt::QueuedConnection);
    }));
    thread->start();
    QTimer::singleShot(500, &loop, &QEventLoop::quit);
    loop.exec(QEventLoop::ExcludeUserInputEvents);
    if (!done.load()) {
        QProgressDialog dialog(what, QObject::tr("Cancel"), 0, 1000, parent);
        dialog.setObjectName(QStringLiteral("progressDialog"));
        dialog.setWindowModality(Qt::WindowModal);
        dialog.setMinimumDuration(0);
        dialog.setAutoReset(false);
        QObject::connect(&dialog, &QProgressDialog::canceled, [&] { cancelled.store(true); });
        QTimer poll;
        QObject::connect(&poll, &QTimer::timeout, [&] { dialog.setValue(permille.load()); });
        poll.start(30);
        dialog.setValue(permille.load());
        dialog.show();
        if (!done.load())
            loop.exec();
    }
    thread->wait();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace kg::widgets

#pragma once
// Long computations off the thread that owns the event loop (the GUI thread, piezoctl's
// main loop): `work` runs on a detached worker thread, `done(result)` runs afterwards on
// the main thread, through its event loop, and only if `context` still exists.
// The identification table, the online model and the tuning searches use this one
// helper, so none of them stalls the event loop and none of them touches a QObject from
// a worker. `context` must live on the application's main thread (done is delivered
// through QCoreApplication's event loop, which outlives every context, so a context
// deleted while the worker runs is never touched).
//
//   runInBackground(this, [data] { return ident::identifyTable(data, s, o); },
//                   [this](ident::ModelTable t) { show(t); });
//
// The worker only sees what `work` captured (copy what it needs, share a cancel flag);
// an exception thrown by `work` reaches `failed(message)` instead of `done`.
#include <QCoreApplication>
#include <QMetaObject>
#include <QObject>
#include <QPointer>
#include <QString>

#ifdef __linux__
#include <sys/resource.h>

#include <cerrno>
#endif

#include <algorithm>
#include <exception>
#include <optional>
#include <thread>
#include <utility>

namespace piezo::data {

// The calling thread yields to the event loop: on Linux its nice value goes up by 10, and
// threads it starts (identifyTable's workers) inherit that. On 2 cores the fits, the
// embedded controller's servo thread and the GUI thread otherwise share the CPU equally
// and the event loop waited up to 50 ms at a time.
inline void lowerThreadPriority() {
#ifdef __linux__
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, 0);  // 0: this thread, on Linux
    if (errno == 0)
        setpriority(PRIO_PROCESS, 0, std::min(19, current + 10));
#endif
}

template <typename Work, typename Done, typename Failed>
void runInBackground(QObject* context, Work work, Done done, Failed failed) {
    QPointer<QObject> guard(context);
    std::thread([guard, work = std::move(work), done = std::move(done),
                 failed = std::move(failed)]() mutable {
        lowerThreadPriority();
        using Result = decltype(work());
        std::optional<Result> result;
        QString error;
        try {
            result.emplace(work());
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        // `guard` is only dereferenced on the main thread, inside the queued call.
        QMetaObject::invokeMethod(
            QCoreApplication::instance(),
            [guard, result = std::move(result), error = std::move(error), done = std::move(done),
             failed = std::move(failed)]() mutable {
                if (!guard)
                    return;
                if (result)
                    done(std::move(*result));
                else
                    failed(error);
            },
            Qt::QueuedConnection);
    }).detach();
}

}  // namespace piezo::data

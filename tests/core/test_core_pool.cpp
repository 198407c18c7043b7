// CorePool, the threads that check the explorer's samples (issue #15: both
// cores while sampling): every index runs once per loop, on more than one
// thread where the machine has the cores, an exception reaches the caller
// and leaves the pool usable. Nothing here waits on a clock: the parallel
// check makes two indices wait for each other, which only two threads can do.
#include <QtTest>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "explorer/CorePool.h"

using namespace mex;

class TestCorePool : public QObject {
    Q_OBJECT
  private slots:
    void everyIndexOncePerLoop() {
        CorePool pool;
        for (size_t n : {0u, 1u, 2u, 7u, 64u, 1000u}) {
            std::vector<std::atomic<int>> runs(n);
            for (int loop = 0; loop < 3; ++loop)
                pool.forEach(n, [&](size_t k) { runs[k].fetch_add(1); });
            for (size_t k = 0; k < n; ++k)
                QCOMPARE(runs[k].load(), 3);
        }
    }

    void resultsDoNotDependOnThreads() {
        std::vector<double> one(500), many(500);
        auto f = [](std::vector<double>& out) {
            return [&out](size_t k) { out[k] = static_cast<double>(k * k) / 7.0; };
        };
        CorePool(1).forEach(one.size(), f(one));
        CorePool().forEach(many.size(), f(many));
        QCOMPARE(one, many);
        QCOMPARE(CorePool(1).threads(), 1u);
    }

    void twoThreadsAtOnce() {
        CorePool pool;
        if (std::thread::hardware_concurrency() < 2) {
            QCOMPARE(pool.threads(), 1u);  // one core: nothing runs beside the caller
            return;
        }
        QVERIFY(pool.threads() >= 2);
        // Indices 0 and 1 each wait until both have started: they finish only
        // if two threads run them at the same time.
        std::mutex m;
        std::condition_variable cv;
        int arrived = 0;
        std::set<std::thread::id> ids;
        bool timedOut = false;
        pool.forEach(2, [&](size_t) {
            std::unique_lock<std::mutex> lock(m);
            ++arrived;
            ids.insert(std::this_thread::get_id());
            cv.notify_all();
            if (!cv.wait_for(lock, std::chrono::seconds(60), [&] { return arrived == 2; }))
                timedOut = true;
        });
        QVERIFY(!timedOut);
        QCOMPARE(ids.size(), size_t(2));
    }

    void anExceptionReachesTheCaller() {
        CorePool pool;
        std::atomic<int> ran{0};
        bool caught = false;
        try {
            pool.forEach(50, [&](size_t k) {
                ran.fetch_add(1);
                if (k == 17)
                    throw std::runtime_error("index 17");
            });
        } catch (const std::runtime_error& e) {
            caught = QString(e.what()) == "index 17";
        }
        QVERIFY(caught);
        QCOMPARE(ran.load(), 50);  // the other indices still ran
        std::atomic<int> after{0};
        pool.forEach(10, [&](size_t) { after.fetch_add(1); });
        QCOMPARE(after.load(), 10);
    }
};

QTEST_GUILESS_MAIN(TestCorePool)
#include "test_core_pool.moc"

#pragma once
// Fixture for suites that run the application's window or its settings:
// keeps the user's own settings, recent files and recovery file out of it.

#include <QCoreApplication>
#include <QSettings>
#include <QTemporaryDir>

namespace mex::test {

/// Points QSettings (user scope) into \p dir under the suite's own
/// application name \p suite. Call from initTestCase().
inline void isolateSettings(const QTemporaryDir& dir, const char* suite) {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir.path());
    QCoreApplication::setOrganizationName("mex-tests");
    QCoreApplication::setApplicationName(suite);
}

/// Also keeps the recovery file in \p dir; \p answer, when given, answers the
/// "restore the last session?" question ("yes" or "no") without a dialog.
inline void isolateRecovery(const QTemporaryDir& dir, const char* answer = nullptr) {
    qputenv("MEX_RECOVERY_DIR", dir.filePath("recovery").toLocal8Bit());
    if (answer)
        qputenv("MEX_RECOVERY_ANSWER", answer);
    else
        qunsetenv("MEX_RECOVERY_ANSWER");
}

}  // namespace mex::test

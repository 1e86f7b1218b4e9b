// Shared helpers of the studio tests: settings in a temporary directory, a sample map.
#pragma once

#include "route/open_cycle_map.hpp"

#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace waymark::test_support {

// Points QSettings and QStandardPaths at a fresh temporary directory for the whole test run.
inline QTemporaryDir& isolateSettings() {
    static QTemporaryDir dir;
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir.path());
    return dir;
}

// The open-cycle sample (paper Fig. 3 in small): its robot map has crossing C twice.
inline const test_maps::OpenCycleMap& sampleMap() {
    static const test_maps::OpenCycleMap m = test_maps::openCycleMap();
    return m;
}

} // namespace waymark::test_support

#pragma once

// Core types carried by the studio's signals, declared to Qt's meta-type system once.

#include "markers/marker_map.hpp"
#include "topo/topo_map.hpp"

#include <QMetaType>

Q_DECLARE_METATYPE(waymark::MarkerMap)
Q_DECLARE_METATYPE(waymark::TopoMap)

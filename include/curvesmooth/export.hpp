#pragma once
// The old name of contours.hpp (contour files, stats JSON, atomic writes), kept so existing includes build.
#include <curvesmooth/contours.hpp>

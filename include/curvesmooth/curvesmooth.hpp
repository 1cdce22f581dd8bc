#pragma once
// Umbrella header: the whole public API of curvesmooth.
#include <curvesmooth/errors.hpp>
#include <curvesmooth/component_counts.hpp>
#include <curvesmooth/contours.hpp>
#include <curvesmooth/formats.hpp>
#include <curvesmooth/geometry.hpp>
#include <curvesmooth/image_header.hpp>
#include <curvesmooth/labels.hpp>
#include <curvesmooth/options.hpp>
#include <curvesmooth/render.hpp>
#include <curvesmooth/simplify.hpp>
#include <curvesmooth/smooth.hpp>
#include <curvesmooth/threshold.hpp>

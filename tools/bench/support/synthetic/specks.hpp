#pragma once
#include "level_set/signed_distance.hpp"

#include <opencv2/core.hpp>

#include <random>
#include <vector>

namespace curvesmooth::synthetic {

/// Specks (foreground clusters on background) and pinholes (background clusters on foreground) of the
/// accuracy bench. Each cluster is 1 to `cluster_max` disks of radius uniform in [radius_min, radius_max] px
/// (rounded, as cv::circle draws them), each further disk touching the one before; a `touching` fraction of the
/// clusters sits on the clean boundary instead, as bumps (specks) and bites (pinholes).
struct SpeckSettings {
  int specks = 40;              // foreground clusters centred on the clean background (or bumps)
  int pinholes = 40;            // background clusters centred on the clean foreground (or bites)
  double radius_min = 1.0;      // px
  double radius_max = 3.0;      // px
  int cluster_max = 1;          // disks per cluster, at most
  double touching = 0.0;        // fraction of clusters centred within a radius of the clean boundary
};

/// Draws the clusters into `mask` (CV_8UC1, 255 = foreground). `clean` is the clean mask and `clean_rings` its
/// outline (pixel units), both of the same size as `mask`. With cluster_max 1 and touching 0 it draws exactly
/// what the bench drew before issue 14 for the same generator state.
void add_specks(cv::Mat& mask, const cv::Mat& clean, const std::vector<Polyline>& clean_rings,
                const SpeckSettings& settings, std::mt19937& random);

}  // namespace curvesmooth::synthetic

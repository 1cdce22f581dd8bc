#include "render/diagonal_contacts.hpp"

namespace curvesmooth {

namespace {

// Clears the weaker foreground pixel of the 2 x 2 block at (r, c) when the block is a checkerboard
// whose corner phi puts outside. Returns whether a pixel was cleared.
bool clear_block(cv::Mat& mask, const PhiAtPixel& phi_at, int r, int c) {
  const unsigned char a = mask.at<unsigned char>(r, c), b = mask.at<unsigned char>(r, c + 1);
  const unsigned char d = mask.at<unsigned char>(r + 1, c), e = mask.at<unsigned char>(r + 1, c + 1);
  if (a != e || b != d || a == b) return false;
  if (phi_at(c + 1.0, r + 1.0) < 0.0) return false;  // the foreground runs through the corner, as 8-connectivity says
  // The foreground pair: the main diagonal when a is foreground, else the other one.
  const cv::Point p = a ? cv::Point(c, r) : cv::Point(c + 1, r);
  const cv::Point q = a ? cv::Point(c + 1, r + 1) : cv::Point(c, r + 1);
  const cv::Point weaker = phi_at(p.x + 0.5, p.y + 0.5) >= phi_at(q.x + 0.5, q.y + 0.5) ? p : q;
  mask.at<unsigned char>(weaker) = 0;
  return true;
}

}  // namespace

int clear_diagonal_contacts(cv::Mat& mask, const PhiAtPixel& phi_at) {
  CV_Assert(mask.type() == CV_8UC1);
  int cleared = 0;
  // Clearing a pixel can make a neighbouring block a checkerboard, so sweep until nothing changes;
  // every sweep but the last clears a pixel, so this ends.
  for (bool changed = true; changed;) {
    changed = false;
    for (int r = 0; r + 1 < mask.rows; ++r)
      for (int c = 0; c + 1 < mask.cols; ++c)
        if (clear_block(mask, phi_at, r, c)) ++cleared, changed = true;
  }
  return cleared;
}

}  // namespace curvesmooth

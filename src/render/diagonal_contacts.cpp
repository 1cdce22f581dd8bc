#include "render/diagonal_contacts.hpp"

#include <cstdint>
#include <cstring>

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

// The first c in [c, last) with row[c] != row[c + 1], else last: a checkerboard block at (r, c) needs one, and a
// mask's rows are mostly long runs, so the runs are skipped eight pixels at a time. Reads the row as it is now,
// after any pixel the sweep cleared before c.
int next_change(const unsigned char* row, int c, int last) {
  for (; c + 8 <= last; c += 8) {
    std::uint64_t here, right;
    std::memcpy(&here, row + c, 8);
    std::memcpy(&right, row + c + 1, 8);
    if (here != right) break;
  }
  while (c < last && row[c] == row[c + 1]) ++c;
  return c;
}

}  // namespace

int clear_diagonal_contacts(cv::Mat& mask, const PhiAtPixel& phi_at) {
  CV_Assert(mask.type() == CV_8UC1);
  int cleared = 0;
  // Clearing a pixel can make a neighbouring block a checkerboard, so sweep until nothing changes;
  // every sweep but the last clears a pixel, so this ends.
  for (bool changed = true; changed;) {
    changed = false;
    const int last = mask.cols - 1;  // blocks start at columns [0, last)
    for (int r = 0; r + 1 < mask.rows; ++r) {
      const unsigned char* row = mask.ptr<unsigned char>(r);
      for (int c = next_change(row, 0, last); c < last; c = next_change(row, c + 1, last))
        if (clear_block(mask, phi_at, r, c)) ++cleared, changed = true;
    }
  }
  return cleared;
}

}  // namespace curvesmooth

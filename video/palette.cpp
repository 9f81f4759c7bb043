#include "video/palette.h"

namespace carry::video::palette {

cv::Scalar robot(int i) {
  // Tableau-like qualitative colours, BGR, none close to the payload's tan.
  static const cv::Scalar colours[] = {
      {180, 119, 31},  {44, 160, 44},   {40, 39, 214},  {189, 103, 148}, {75, 86, 140},
      {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23},  {0, 0, 0},
  };
  return colours[((i % 10) + 10) % 10];
}

}  // namespace carry::video::palette

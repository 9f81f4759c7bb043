#include "sandbox/run/drawing.h"

namespace carry::sandbox {

std::string no_drawing_message(const std::string& what) {
  return what + ": nothing draws here: carry's core component has no OpenCV or cairo; link carry::video and "
                "give carry::sandbox::video_drawing() (sandbox/drawing/video_drawing.h) as the options' drawing";
}

}  // namespace carry::sandbox

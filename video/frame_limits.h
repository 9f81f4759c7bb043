#pragma once
// The least frame the renderer draws; the window keeps its scene at least this large.

namespace carry::video {

constexpr int kMinFrameWidth = 320, kMinFrameHeight = 240;  ///< [px]

}  // namespace carry::video

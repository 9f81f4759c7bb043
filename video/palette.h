#pragma once
// Colours (OpenCV BGR) shared by the world view, the charts and the figures, so
// a robot has the same colour everywhere.

#include <opencv2/core.hpp>

namespace carry::video::palette {

/// A distinct colour for robot i (cycles after 10).
cv::Scalar robot(int i);

inline const cv::Scalar kBackground(250, 250, 250);
inline const cv::Scalar kGrid(225, 225, 225);
inline const cv::Scalar kText(40, 40, 40);
inline const cv::Scalar kPayload(96, 168, 236);        // warm tan, far from every robot colour
inline const cv::Scalar kPayloadEdge(40, 80, 120);
inline const cv::Scalar kDesiredLine(60, 140, 60);
inline const cv::Scalar kTrail(150, 110, 60);
inline const cv::Scalar kVelocity(20, 20, 20);          // black: no robot of the first nine
inline const cv::Scalar kRoute(200, 120, 160);        // planned goal lines (violet)
inline const cv::Scalar kRouteActive(160, 40, 120);
inline const cv::Scalar kObstacle(120, 120, 120);
inline const cv::Scalar kObstacleEdge(60, 60, 60);
inline const cv::Scalar kPatch(110, 190, 200);           // friction patches of the floor (khaki)
inline const cv::Scalar kFailed(30, 30, 30);            // the cross on a failed robot
inline const cv::Scalar kGoal(60, 160, 40);             // the goal region (green)
inline const cv::Scalar kAvoiding(0, 140, 230);        // a robot steering or repelled (orange)
inline const cv::Scalar kBlocked(30, 30, 200);          // a robot that sees no free way (red)
inline const cv::Scalar kSeriesX(180, 90, 20);         // x components (blue)
inline const cv::Scalar kSeriesY(40, 40, 200);         // y components (red)

}  // namespace carry::video::palette

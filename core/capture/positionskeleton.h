#pragma once
// A skeleton rebuilt from joint positions, so that a position capture becomes an ordinary clip
// (mapping, notation, editing, synthesis and BVH export work on it unchanged): segment lengths
// are the capture's medians, the rest pose stands with arms out to the sides (a T-pose), and
// each frame's joint rotations point every segment where the capture has it.

#include "bvh/clip.h"
#include "capture/kinectcsv.h"

namespace kg::core {

// The Kinect capture as a clip: ROOT SpineBase with position and rotation channels, every other
// joint with rotation channels (Zrotation Xrotation Yrotation), in centimetres, Y up and the
// performer facing +Z at rest (the camera's x and z turned half a turn about y). Each segment
// from a joint to its one child (or, at the spine base, the spine shoulder and the wrists, to its
// main child) points exactly along the capture; the other children of those joints keep the
// median offset the capture shows them at, in their parent's frame.
Clip clipFromPositions(const PositionCapture& capture);

} // namespace kg::core

#pragma once
// The bundled sample: a CMU-style 31-joint skeleton dancing for 10 seconds at 120 fps.
// Everything here is made by this program; nothing is taken from a capture.

#include "bvh/clip.h"

namespace kg::samplegen {

// The whole clip: hierarchy, 1200 frames, frame time 1/120 s. Deterministic.
core::Clip makeSampleClip();

} // namespace kg::samplegen

// The scene's frame rate and the one place that converts times with it (docs/language.md
// §5): durations in seconds become whole frames in resolve, accelerations per second²
// become per frame² where gravity and wind read them.
#pragma once

#include <cmath>

namespace ctl {

struct Units {
  double fps = 25;
  // Seconds to whole frames, rounded.
  double framesIn(double seconds) const { return std::round(seconds * fps); }
  // An acceleration in units per second² to units per frame².
  double perFrame2(double perSecond2) const { return perSecond2 / (fps * fps); }
};

}  // namespace ctl

// Keyed parameters (§4.2, SPEC §7): the one rule every parameter follows. A key
// names its frames (a..b, or one frame) and an end value; its start value is the
// value already planned at its first frame, else the value at the nearest
// preceding keyed frame, else the object's declared value, else the default — or
// its own `from` when written. Frames after a key hold its last value; frames
// before the first key have the declared (or default) value. A key that overlaps
// an earlier one replaces it from its first frame on.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/motion/gravity.h"
#include "compiler/motion/interpolation.h"
#include "compiler/plan/provenance.h"
#include "compiler/sema/program.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

// One parameter of one object, one value per frame of the scene.
struct Channel {
  int first = 0;  // frame of values[0]
  std::vector<double> values;
  std::vector<Origin> origins;
  double at(int frame) const;
};

// The value a channel has before any key, and where it was written (invalid: the default).
struct Initial {
  double value = 0;
  SourceRange declared;
};

// What one key puts on its frames, given its start value and the speed carried into it
// (value at the first frame minus the value at the frame before; 0 when there is none).
struct KeyValues {
  // Frames a, a + 1, …: at most b − a + 1 values. Fewer: the key stops early and the frames
  // after it are not its own (gravity's residual frames after impact, §5.3.4).
  std::vector<double> values;
  bool direct = false;  // every frame set by the key itself (heading point/track/…): "keyed"
  std::string detail;   // for the read-out: "faired", "gravity fall", "point (2, 1)"
  std::string error;    // reported at the key; the key is then skipped
  std::string warning;
  DiagCode warningCode = DiagCode::None;
};

using KeyFill = std::function<KeyValues(const decl::Key& key, double start, double speed)>;

// Plans one channel over frames first..last from its keys (in script order; they are taken
// by first frame, script order breaking ties). A key reaching outside first..last is clipped.
// Overlapping keys (one starting before the previous one's last frame) are warned about.
Channel planChannel(int first, int last, const Initial& initial,
                    const std::vector<const decl::Key*>& keys, const KeyFill& fill,
                    Diagnostics& diags);

// ctl::Interp for a declared interpolation; none for Gravity (not a function of t alone).
std::optional<Interp> curveOf(decl::Interp i);

// The fill for a plain scalar key: the interpolation curves of compiler/motion/interpolation.h, and
// for height, gravity (§5.3.4): a fall from the carried speed to the end height or the
// ground, or a throw solved to meet the end height at the end frame.
KeyValues scalarKey(const decl::Key& key, double start, double speed, const Gravity& gravity);

}  // namespace ctl

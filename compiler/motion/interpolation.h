// Keyed-parameter in-betweens (§4.2). One rule for every parameter: a start value, an end
// value and a fraction t of the way from the start frame to the end frame. The kinds are the
// motion-segment curves of §3.4.1 reused for parameters; "gravity" is not a function of t alone
// and lives in compiler/motion/gravity.h.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ctl {

enum class Interp {
  Linear,      // §4.2.1: the difference divided equally between the frames
  Faired,      // (3.4a) over [0,π], normalised: (1 − cos πt)/2; slow in, slow out
  Constant,    // §4.2.1: the start value is held until the end frame, which jumps to the end
  Accelerate,  // (3.4a) over [0,π/2]: 1 − cos(πt/2); slow out of the start, fast into the end
  Decelerate,  // (3.4b): sin(πt/2); fast out of the start, slow into the end
};

// A name for tables and messages: "linear", "faired", "constant", "accelerate", "decelerate".
std::string_view interpName(Interp kind);

// Fraction of the change reached at t: 0 at t = 0, 1 at t = 1. t is clamped to [0,1].
// Constant gives 0 for every t < 1 and 1 at t = 1 (the hold-then-jump of §4.2.1, where every
// in-between keeps the start value and the keyed end frame takes the end value).
double ease(Interp kind, double t);

// The parameter's value at t: start + (end − start)·ease(kind, t).
double value(Interp kind, double start, double end, double t);

// A per-frame series of one parameter (offset 0 = its start frame), or why it could not be
// made. Effects modules return these; the caller turns a non-empty error into a diagnostic at
// the statement that asked for it.
struct Series {
  std::vector<double> values;
  std::string error;  // empty when the arguments were valid
  bool ok() const { return error.empty(); }
};

// The in-betweens of a key spanning `frames` frames (end frame − start frame): frames + 1
// values, value(kind, start, end, i/frames) at offset i. frames = 0 is a single-frame key
// (§4.2: the same location picked twice) and gives {end}. frames < 0 is an error.
Series inbetweens(Interp kind, double start, double end, int frames);

}  // namespace ctl

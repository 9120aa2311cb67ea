// Where each planned value came from (§4.3.1, the status function: "whether a
// particular parameter has been defined"). The planner can record, per object,
// parameter and frame, the statement that decided the value and how: keyed
// there, interpolated by a key (and where that key's start value came from),
// held after a key, declared in the object's block, placed by a path, or the
// default. `ctl status` prints it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "compiler/syntax/source.h"

namespace ctl {

enum class Source {
  Default,       // nothing sets it
  Declared,      // the object's block: `at (…)`, `lens 45deg`, `intensity 0.8`
  Keyed,         // a key sets it at this frame (its end frame, a single frame, or a mode
                 // such as heading point/track/tangent that decides every frame itself)
  Interpolated,  // an in-between of a key
  Held,          // after a key: its last value carries on
  Path,          // placed along a track by a motion segment (§3.3)
  Computed,      // worked out by the planner from other values (a pose cycle, squash axis)
  Table,         // read from an animation table: no script to point at
};

// Where a key's start value came from (SPEC §7's one rule).
enum class Start {
  None,       // not an interpolation
  Explicit,   // the key's own `V -> …`
  Existing,   // the value already planned at the key's first frame
  Preceding,  // the nearest preceding keyed frame
  Declared,   // the object's declared value
  Default,    // the parameter's default
};

// A helper that changed the value after the object's own motion (wind, stagger, …).
struct Effect {
  std::string what;  // "wind force 5", "stagger", "anticipation"
  SourceRange at;
};

struct Origin {
  Source source = Source::Default;
  SourceRange at;      // the statement that decided it (invalid for Default)
  std::string detail;  // "faired, frames 40..80", "point (2, 1)", "held since frame 60"
  Start start = Start::None;
  SourceRange startAt;  // Existing/Preceding: the statement that set that value; Declared: it
  int startFrame = 0;   // Existing/Preceding: the frame whose value was taken
  std::vector<Effect> effects;
};

// Per object code, per parameter name, one Origin per frame from firstFrame.
struct Provenance {
  int firstFrame = 0;
  std::map<int, std::map<std::string, std::vector<Origin>>> objects;

  // The origin of a parameter at a frame, or nullptr when none was recorded.
  const Origin* find(int object, const std::string& param, int frame) const;
};

// "keyed", "interpolated", … and "explicit", "existing", …: stable words for JSON.
const char* sourceName(Source s);
const char* startName(Start s);
// "scene.ctl:12", or "" for an invalid range.
std::string location(const SourceRange& r);
// One line for a person: "interpolated (faired, frames 40..80) by scene.ctl:39; start value:
// the existing value at frame 40 (scene.ctl:38)".
std::string describe(const Origin& o);

}  // namespace ctl

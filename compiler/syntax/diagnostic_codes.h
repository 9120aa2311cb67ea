// Every diagnostic's stable code, in one table: its name in the code, the code as
// shown (JSON, `--Werror`, `nowarn` with '_' for '-'), its severity and one line
// of doc. docs/language.md §9 lists them from this table (a test checks the two
// agree); the motion verifier's findings (compiler/motion/verifier.h) are here too.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace ctl {

enum class Severity { Note, Warning, Error };

// X(Name, "code", Severity, "what it reports")
#define CTL_DIAGNOSTIC_CODES(X)                                                                  \
  /* reading files and lexing */                                                                 \
  X(Unreadable, "unreadable", Error, "a script given on the command line cannot be read")        \
  X(FileTooLarge, "file-too-large", Error, "a script is larger than the compiler reads")         \
  X(InvalidUtf8, "invalid-utf8", Error, "a script is not UTF-8 text")                            \
  X(BadCharacter, "bad-character", Error, "a character that is no part of the language")         \
  X(Internal, "internal", Error,                                                                 \
    "a parse tree the compiler does not expect: a bug, please report")                           \
  X(StringEscape, "string-escape", Error,                                                        \
    "a string's backslash escape is not one the language has")                                   \
  X(NumberRange, "number-range", Error, "a number too large, or not finite")                     \
  X(NumberUnderflow, "number-underflow", Warning, "a number too small to represent becomes 0")   \
  /* parsing */                                                                                  \
  X(Syntax, "syntax", Error, "the parser's error: what was expected, and where")                 \
  X(TooDeep, "too-deep", Error, "blocks or brackets nested deeper than the parser allows")       \
  /* imports and model files */                                                                  \
  X(BadImport, "bad-import", Error, "an import that is not `import \"file.ctl\"`")               \
  X(ImportNotFound, "import-not-found", Error, "an imported file is in no include folder")       \
  X(ImportCycle, "import-cycle", Error, "a file imports itself, directly or through others")     \
  X(ImportUnreadable, "import-unreadable", Error, "an imported file cannot be read")             \
  X(ModelFileNotFound, "model-file-not-found", Error, "a model description file does not exist") \
  X(ModelFileUnreadable, "model-file-unreadable", Error,                                         \
    "a model description file cannot be read")                                                   \
  X(UnusedModelFilePart, "unused-model-file-part", Warning,                                      \
    "a part of a model description file that nothing in the script uses")                        \
  /* statements and their values */                                                              \
  X(UnknownStatement, "unknown-statement", Error, "a statement word the context does not have")  \
  X(UnknownKeyword, "unknown-keyword", Error, "a keyword an Appendix A file does not have")      \
  X(UnknownType, "unknown-type", Error, "a primitive type an Appendix A file does not have")     \
  X(Misplaced, "misplaced", Error, "a statement or field outside the block it belongs to")       \
  X(UnexpectedBinding, "unexpected-binding", Error,                                              \
    "a `name =` binding on a statement without one")                                             \
  X(UnexpectedBlock, "unexpected-block", Error, "a block on a statement that takes none")        \
  X(MissingBlock, "missing-block", Error, "a statement that needs a block has none")             \
  X(MissingName, "missing-name", Error, "a statement that needs a name has none")                \
  X(BadName, "bad-name", Error, "a name that is not a word")                                     \
  X(DuplicateName, "duplicate-name", Error, "a name defined twice")                              \
  X(DuplicateProperty, "duplicate-property", Error, "a property given twice in one block")       \
  X(DuplicateScene, "duplicate-scene", Error, "a second `scene` statement")                      \
  X(DuplicatePath, "duplicate-path", Error, "a second path for one object")                      \
  X(MissingValue, "missing-value", Error, "a value or keyword the statement needs is missing")   \
  X(ExtraValue, "extra-value", Error, "a value after the statement's last one")                  \
  X(BadValue, "bad-value", Error, "a value of the wrong kind for its place")                     \
  X(BadNumber, "bad-number", Error,                                                              \
    "a number in an Appendix A file that is not one, or not whole")                              \
  X(BadExpression, "bad-expression", Error,                                                      \
    "a CSG expression in an Appendix A file that does not parse")                                \
  X(NotInteger, "not-integer", Error, "a whole number is needed")                                \
  X(OutOfRange, "out-of-range", Error, "a value outside its range")                              \
  X(MissingUnit, "missing-unit", Error,                                                          \
    "a value that needs a unit (deg, frames, s, per s2) has none")                               \
  X(VectorSize, "vector-size", Error, "a vector with the wrong number of components")            \
  X(MissingFrames, "missing-frames", Error,                                                      \
    "a keyed statement without `frames A..B` or `frame N`")                                      \
  X(TooFewPoints, "too-few-points", Error, "a track with fewer points than its kind needs")      \
  X(EmptyModel, "empty-model", Error, "a model that displays nothing")                           \
  X(EmptyPath, "empty-path", Error, "a path without motion segments")                            \
  X(UnknownWarning, "unknown-warning", Error, "`nowarn` names no warning")                       \
  X(UnknownWord, "unknown-word", Error,                                                          \
    "a misspelt word in a statement, with the word it may be (`frams` for `frames`)")            \
  X(UnknownUnit, "unknown-unit", Error,                                                          \
    "a unit's name spelt out (`40 degrees`): the unit words are `deg` and `rad`")                \
  X(EmptyScript, "empty-script", Warning, "a script with no statements")                         \
  X(NoScene, "no-scene", Error,                                                                  \
    "`compile`, `render` and the other commands that plan a script need its `scene`")            \
  /* names */                                                                                    \
  X(UnknownName, "unknown-name", Error, "a name that is not defined")                            \
  X(WrongKind, "wrong-kind", Error, "a name or statement of the wrong kind for its place")       \
  X(FrameOrder, "frame-order", Error,                                                            \
    "an end before its start (a scene's frames, a cue and a cut)")                               \
  X(FrameRange, "frame-range", Error, "frames outside the scene's")                              \
  X(MissingMass, "missing-mass", Error,                                                          \
    "the mass facility on an object without a mass, or not a cast member")                       \
  X(FollowCycle, "follow-cycle", Error, "paths that follow each other in a circle")              \
  X(ShotOverlap, "shot-overlap", Warning, "two shots share frames")                              \
  X(ShotGap, "shot-gap", Warning, "frames that no shot covers")                                  \
  /* planning */                                                                                 \
  X(NotSupported, "not-supported", Error, "a construct this release does not handle yet")        \
  X(BadTrack, "bad-track", Error, "a track that cannot be evaluated")                            \
  X(EmptySegment, "empty-segment", Error,                                                        \
    "a motion segment that ends where the object already is")                                    \
  X(PastTrackEnd, "past-track-end", Error,                                                       \
    "a segment or a motion that runs past the end of its track")                                 \
  X(PathCutBySceneEnd, "path-cut-by-scene-end", Warning,                                         \
    "a path whose motion goes on after the scene's last frame")                                  \
  X(BadKey, "bad-key", Error, "a keyed change that cannot be planned")                           \
  X(OverlappingKeys, "overlapping-keys", Warning, "two keys of one parameter share frames")      \
  X(FallTooShort, "fall-too-short", Warning,                                                     \
    "a gravity fall too short to reach the height it is keyed to")                               \
  X(BadStagger, "bad-stagger", Error, "a stagger that cannot be planned")                        \
  X(BadAnticipation, "bad-anticipation", Error, "an anticipation that cannot be planned")        \
  X(NeverAppears, "never-appears", Warning,                                                      \
    "an object cued after the scene ends or cut before it starts")                               \
  X(WindNoMass, "wind-no-mass", Warning, "wind blows on a cast member without a mass")           \
  X(WindTopples, "wind-topples", Warning, "the wind would tilt a cast member past 90deg")        \
  X(Collision, "collision", Warning,                                                             \
    "two cast members' bounding spheres overlap (`collisions warn`)")                            \
  /* the motion verifier (§3.6) */                                                              \
  X(ConstantFromRest, "constant-from-rest", Warning,                                             \
    "§3.6.1 (i): a stationary object is set to constant speed without first accelerating")       \
  X(ConstantOvershoot, "constant-overshoot", Warning,                                            \
    "§3.6.1 (ii): one frame at the constant speed overshoots the segment")                       \
  X(DecelerationNotSmooth, "deceleration-not-smooth", Warning,                                   \
    "§3.6.1 (iii): the deceleration cannot be fitted in smoothly")                               \
  X(SuddenHalt, "sudden-halt", Warning,                                                          \
    "§3.6.1 (iv): a hold while the object is still moving fast")                                 \
  X(MassEntersMoving, "mass-enters-moving", Warning,                                             \
    "§3.6.3: the mass facility on an object that enters already moving")                         \
  X(AccelerationNotSmooth, "acceleration-not-smooth", Warning,                                   \
    "§3.4.5: the acceleration curve ignores the incoming speed")                                 \
  X(AccelerationSlowsDown, "acceleration-slows-down", Warning,                                   \
    "an acceleration shorter than the current speed covers in its frames")                       \
  X(DecelerationSpeedsUp, "deceleration-speeds-up", Warning,                                     \
    "a deceleration longer than the current speed covers in its frames")                         \
  X(LawRejected, "law-rejected", Warning,                                                        \
    "§3.4.3: the law asked for would reverse the object; the trigonometric curve is used")       \
  X(MassDecelerationTooLong, "mass-deceleration-too-long", Warning,                              \
    "§3.5.2: decelerating for longer than it accelerated")                                       \
  X(DecelerateFromRest, "decelerate-from-rest", Error,                                           \
    "§3.6.2 (i): a stationary object asked to decelerate")                                       \
  X(DecelerationTooLong, "deceleration-too-long", Error,                                         \
    "§3.6.2 (ii): a one-frame deceleration longer than the distance at the current speed")       \
  X(AccelerationTooShort, "acceleration-too-short", Error,                                       \
    "§3.6.2 (iii): an acceleration over less distance than one frame at the current speed")      \
  X(ConstantNeedsFrames, "constant-needs-frames", Error,                                         \
    "constant speed from rest with no frame count: there is no speed to keep")                   \
  X(InvalidSegment, "invalid-segment", Error,                                                    \
    "a segment with a negative length, no frames or no mass")

enum class DiagCode {
  None,  // a diagnostic without a code (shown without one)
#define CTL_DIAGNOSTIC_ENUM(name, code, severity, doc) name,
  CTL_DIAGNOSTIC_CODES(CTL_DIAGNOSTIC_ENUM)
#undef CTL_DIAGNOSTIC_ENUM
};

struct DiagCodeInfo {
  DiagCode id;
  std::string_view code;  // "" for DiagCode::None
  Severity severity;
  std::string_view doc;
};

const DiagCodeInfo& diagCodeInfo(DiagCode id);
// Every code of the table, in its order (not DiagCode::None).
const std::vector<DiagCodeInfo>& diagCodes();
// The code written as `code` ("sudden-halt"), if there is one.
std::optional<DiagCode> diagCodeNamed(std::string_view code);

}  // namespace ctl

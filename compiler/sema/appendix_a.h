// The thesis' own model description format (Appendix A: "the object and lighting
// description files required to model a three dimensional scene"), read into the
// same declarations as models written in the language, so that old models load
// alongside new ones (§2.4: "compatible with any type of modelling system").
//
// Line based: a keyword as printed (upper case, OCR spaces removed), then its
// values. `MATERIAL name`, `PRIMITIVE name`, `DISPLAY expr` and `LT_TYPE t` open a
// block whose fields follow; `DISPLAY` ends with `MADE_OF material`. Names are one
// word. `#` and `//` start a comment. docs/model-files.md has the whole format.
#pragma once

#include <optional>
#include <vector>

#include "compiler/sema/program.h"
#include "compiler/syntax/diagnostics.h"
#include "compiler/syntax/source.h"

namespace ctl {

// Appendix A's viewing fields: "image resolution", "screen dimensions", "location
// of view point", "location towards which the viewer points", "rotation of the
// screen". Read and kept; a script's own cameras and scene are used instead.
struct AppendixCamera {
  std::optional<int> xmax, ymax;                // XMAX, YMAX: pixels
  std::optional<decl::Vec3> screen;             // SCREEN: three numbers as printed
  std::optional<decl::Vec3> view, sceneCentre;  // VIEW, SCENE_CENTRE
  std::optional<double> screenRotation;         // SCR_ROT, degrees
};

// What one file holds. Every entity's range points into the file.
struct ModelFile {
  std::vector<decl::Material> materials;  // in file order
  decl::Model model;                      // its primitives and displays; the caller names it
  std::vector<decl::Object> lights;       // kind Light, named light1, light2, … in file order
  std::optional<decl::Rgb> background;    // BCOLOR
  std::optional<double> fog;              // FOG
  AppendixCamera camera;
  SourceRange lightingAt, cameraAt;  // the first lighting (LT_*, BCOLOR, FOG) and camera keyword

  bool hasLighting() const { return lightingAt.valid(); }
  bool hasCamera() const { return cameraAt.valid(); }
};

// The keywords, for "did you mean" and the documentation test.
const std::vector<std::string>& modelFileKeywords();

// False when the file is not one: binary, or its first word is no keyword nor near one.
// Such a file (an `import "/etc/passwd"` of a model) is refused without reading it, so
// that no diagnostic shows its lines.
bool looksLikeModelFile(const SourceFile& file);

// Reads `file` (keep it alive while diagnostics are printed): every mistake is an
// error at its line and column in the file. What could be read is returned either way.
ModelFile readModelFile(const SourceFile& file, Diagnostics& diags);

}  // namespace ctl

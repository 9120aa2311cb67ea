// The set and cast menus (thesis §2.4.1, §2.4.2, §5.2; Figs 2.2, 2.6): "a front
// elevation of this scene model will usually give a good feel for the appearance of the
// set and such a view is rendered using the ray tracer". Each entry — a one-frame table
// holding a set's models and lights, or one cast member (compiler/plan/catalogue_entries.h) —
// is ray traced from a camera in front of it, on the axis of its bounding box and framing
// it, and the views are laid out on one sheet, each labelled with its name.
#pragma once

#include <string>
#include <vector>

#include "runtime/image/contact_sheet.h"
#include "runtime/image/image.h"
#include "runtime/trace/scene.h"
#include "runtime/trace/shapes.h"
#include "table/table.h"

namespace ctl::runtime {

// Which side the camera stands on. A set is open toward -z, where its cameras stand
// (stdlib/README.md), so it is seen from -z looking along +z (heading 0); a cast member
// faces +z, so it is seen from +z looking back along -z (heading 180).
enum class Elevation { set, cast };

struct CatalogueSettings {
  int width = 240;         // of each view; its height is 3/4 of it
  int samplesPerAxis = 2;  // anti-aliasing: n × n samples a pixel
  int columns = 4;
  double lens = 40;    // the camera's lens angle, degrees
  double fill = 0.85;  // the front of the box fills this share of the width or height
  Rgb castBackground{0.18, 0.2, 0.26};  // behind a cast member (a set has its own)
  std::string title;                    // a line above the views; empty: none
};

// The boxes a view frames: those of every solid of every instance — of each side of a
// union apart — carried through the instance's transform. Flat solids (a floor, the ground: less
// than 1/20 as high as wide) and unbounded ones (a plane by itself) count only when nothing else
// does, so a landscape's 160-unit ground does not shrink its dome to a dot. A scene with nothing in
// it gives the unit box about the origin.
std::vector<Aabb> framingBoxes(const Scene& scene);

// The camera on the axis of the boxes' union — level, at the height of its centre and in
// line with it across — as near as it can be with every corner of every box inside the
// middle `fill` of the picture's width and height; the nearest box that sets the
// distance reaches that share exactly.
Camera frontElevation(const std::vector<Aabb>& boxes, Elevation elevation, double aspect,
                      double lens, double fill);

// One entry's view. The entry's table has no camera: one is added at frontElevation of
// its framingBoxes; a table without lights also gets a key light above the camera to
// the left and a fill light from behind it; a table without a set, castBackground.
// Throws std::runtime_error when the table's models are inconsistent.
Image renderElevation(const table::Table& entry, Elevation elevation,
                      const CatalogueSettings& settings);

struct CatalogueCell {
  std::string label;
  Image image;
};

// The views in rows of `columns`, each with its label under it (runtime/image/contact_sheet.h).
Image catalogueSheet(const std::vector<CatalogueCell>& cells, const CatalogueSettings& settings,
                     SheetLayout* layout = nullptr);

}  // namespace ctl::runtime

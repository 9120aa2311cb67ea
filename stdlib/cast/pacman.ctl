// Pacman (§2.4.2, Fig 2.7): a yellow ball with a wedge cut out for a mouth, in three
// poses at three mouth openings. Shown in turn at successive frames they make his
// chomp:
//   cast pac = pac0 { cycle chomp = pac0 pac1 pac2 pac1 }
// The ball has radius 1 and stands on y = 0; the mouth opens toward +z, the
// direction of heading 0 (so `heading tangent` makes him chomp where he goes).
//
// The wedge is two half-spaces (a plane is the solid y <= 0) turned about the x
// axis: `upper` keeps y <= z·tan(a), `lower` keeps y >= -z·tan(a); together they
// hold the points in front of the mouth's hinge within a of the horizontal.
import "stdlib/materials.ctl"

material pac_yellow { color (1, 0.9, 0); surface 0.9; reflection 0.4 }

// Mouth almost shut: a 10deg wedge (half-angle 5deg).
model pac0 {
  primitive ball = sphere { center (0, 1, 0) }
  primitive upper = plane { center (0, 1, 0); rotation (-5, 0, 0) deg }
  primitive lower = plane { center (0, 1, 0); rotation (185, 0, 0) deg }
  primitive l_eye = sphere { center (-0.35, 1.7, 0.45); scale 0.12 }
  primitive r_eye = sphere { center (0.35, 1.7, 0.45); scale 0.12 }
  display ball - upper * lower made_of pac_yellow
  display l_eye + r_eye made_of black_eyes
}

// Mouth half open: 50deg (half-angle 25deg).
model pac1 {
  primitive ball = sphere { center (0, 1, 0) }
  primitive upper = plane { center (0, 1, 0); rotation (-25, 0, 0) deg }
  primitive lower = plane { center (0, 1, 0); rotation (205, 0, 0) deg }
  primitive l_eye = sphere { center (-0.35, 1.7, 0.45); scale 0.12 }
  primitive r_eye = sphere { center (0.35, 1.7, 0.45); scale 0.12 }
  display ball - upper * lower made_of pac_yellow
  display l_eye + r_eye made_of black_eyes
}

// Mouth wide open: 90deg (half-angle 45deg).
model pac2 {
  primitive ball = sphere { center (0, 1, 0) }
  primitive upper = plane { center (0, 1, 0); rotation (-45, 0, 0) deg }
  primitive lower = plane { center (0, 1, 0); rotation (225, 0, 0) deg }
  primitive l_eye = sphere { center (-0.35, 1.7, 0.45); scale 0.12 }
  primitive r_eye = sphere { center (0.35, 1.7, 0.45); scale 0.12 }
  display ball - upper * lower made_of pac_yellow
  display l_eye + r_eye made_of black_eyes
}

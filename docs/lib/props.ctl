// A small library for the import example in docs/language.md: no scene, only
// declarations that a script can use after `import "lib/props.ctl"`.
material wood { color (0.55, 0.35, 0.2); surface 0.9 }

model crate {
  primitive box = cube { scale 0.5 }
  display box made_of wood
}

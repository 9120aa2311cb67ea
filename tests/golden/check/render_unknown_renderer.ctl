// A renderer that does not exist.
scene "t" { start 1; end 100 }
render { renderer raytrace }

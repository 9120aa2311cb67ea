// args: --max-errors 3
// --max-errors 3: five errors, three shown and the rest counted.
scene "t" { start 1; end 100 }
material a { surface 2 }
material b { surface 2 }
material c { surface 2 }
material d { surface 2 }
material e { surface 2 }

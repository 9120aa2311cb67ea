// 'collisions' with no value.
scene "t" { start 1; end 100 }
collisions

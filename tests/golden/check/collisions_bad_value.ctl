// 'collisions' with a value other than 'warn'.
scene "t" { start 1; end 100 }
collisions on

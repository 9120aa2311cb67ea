// 'wind' without its direction.
scene "t" { start 1; end 100 }
wind force 5

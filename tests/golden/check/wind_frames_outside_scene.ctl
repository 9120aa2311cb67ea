// Wind blowing beyond the scene's end.
scene "t" { start 1; end 100 }
wind force 5 from 90deg frames 50..150

// A block on a top-level statement that takes none.
scene "t" { start 1; end 100 }
wind force 3 from 90deg {}

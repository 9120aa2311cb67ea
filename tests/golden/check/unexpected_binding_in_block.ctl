// A 'name =' binding on a statement that takes none.
scene "t" { start 1; end 100; fps rate = 25 }

// A model the stdlib defines, used without its import: the note names the import.
scene "t" { start 1; end 100 }
cast chief = robot { mass 40 }

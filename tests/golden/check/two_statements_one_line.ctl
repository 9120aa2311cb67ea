// Two statements on one line without ';' between them.
scene "t" { start 1 end 100 }

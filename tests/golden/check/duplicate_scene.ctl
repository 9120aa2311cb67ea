// A second scene statement.
scene "t" { start 1; end 100 }
scene "again" { start 1; end 50 }

// A control character (form feed) in the script.
scene "t" { start 1; end 100 }


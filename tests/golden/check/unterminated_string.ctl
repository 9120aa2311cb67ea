// A string with no closing quote on its line.
scene "inspection { start 1; end 100 }

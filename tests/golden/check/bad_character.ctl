// A character that is not part of the language ('#' is not a comment).
scene "t" { start 1; end 100 }
wind force 3 from 90deg # a light breeze

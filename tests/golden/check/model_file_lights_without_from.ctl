// A set's 'lights' statement without 'from'.
scene "t" { start 1; end 100 }
set studio { lights "lib/lights_only.mdl" }

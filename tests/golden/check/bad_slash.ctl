// A single '/' where a comment ('//') was meant.
scene "t" { start 1; end 100 }
/ the wind comes later

// A model file with the scan's letter O for a zero angle (Ox for 0x).
scene "t" { start 1; end 100 }
model robot from "lib/letter_o.mdl"

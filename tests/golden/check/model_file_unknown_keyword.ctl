// A model file (Appendix A) with a misspelt keyword: COLOUR for COLOR.
scene "t" { start 1; end 100 }
model robot from "lib/unknown_keyword.mdl"

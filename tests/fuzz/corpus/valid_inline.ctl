cast a = box { size (1, 1, 1); color (1, 0, 0) }; cast b = ball { radius 2 }
move a; move b;;
; ;
empty {}
nested { inner { deepest 1 } }

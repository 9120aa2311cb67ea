display a + * b
display (a - b
display
display a b c + d
display ) a (

x {display } a
x {display } a
x {display } a
x {) y {) y {

// A scene number out of range.
scene "t" { number -1; start 1; end 100 }

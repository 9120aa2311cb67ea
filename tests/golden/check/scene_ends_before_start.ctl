// A scene that ends before it starts.
scene "t" { start 100; end 1 }

// An ambient colour has three components, each 0 to 1.
set night { ambient (0.1, 0.1) }

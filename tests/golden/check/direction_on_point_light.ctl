// 'direction' on a point light, which shines every way.
scene "t" { start 1; end 100 }
light key = point { direction (0, -1, 0) }

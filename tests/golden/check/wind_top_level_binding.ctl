// A 'name =' binding on 'wind'.
scene "t" { start 1; end 100 }
wind gust = force 5 from 90deg

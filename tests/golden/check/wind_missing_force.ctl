// 'wind' without 'force'.
scene "t" { start 1; end 100 }
wind 5 from 90deg

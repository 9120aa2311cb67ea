// A track with nothing after 'NAME ='.
scene "t" { start 1; end 100 }
track floor =

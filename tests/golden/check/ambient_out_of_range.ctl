// The ambient level is a share of full light: 0 to 1.
set night { ambient 1.5 }

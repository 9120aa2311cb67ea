// A display's shape is at most 64 operators deep (table/limits.h, the table reader's limit
// too): 65 terms are 64 operators deep and check; 66 are refused.
scene "deep" { start 1; end 1 }
material m { color (1, 0, 0) }
model chain {
  primitive p0 = sphere { center (0, 0, 0); scale 0.5 }
  primitive p1 = sphere { center (1, 0, 0); scale 0.5 }
  primitive p2 = sphere { center (2, 0, 0); scale 0.5 }
  primitive p3 = sphere { center (3, 0, 0); scale 0.5 }
  primitive p4 = sphere { center (4, 0, 0); scale 0.5 }
  primitive p5 = sphere { center (5, 0, 0); scale 0.5 }
  primitive p6 = sphere { center (6, 0, 0); scale 0.5 }
  primitive p7 = sphere { center (7, 0, 0); scale 0.5 }
  primitive p8 = sphere { center (8, 0, 0); scale 0.5 }
  primitive p9 = sphere { center (9, 0, 0); scale 0.5 }
  primitive p10 = sphere { center (10, 0, 0); scale 0.5 }
  primitive p11 = sphere { center (11, 0, 0); scale 0.5 }
  primitive p12 = sphere { center (12, 0, 0); scale 0.5 }
  primitive p13 = sphere { center (13, 0, 0); scale 0.5 }
  primitive p14 = sphere { center (14, 0, 0); scale 0.5 }
  primitive p15 = sphere { center (15, 0, 0); scale 0.5 }
  primitive p16 = sphere { center (16, 0, 0); scale 0.5 }
  primitive p17 = sphere { center (17, 0, 0); scale 0.5 }
  primitive p18 = sphere { center (18, 0, 0); scale 0.5 }
  primitive p19 = sphere { center (19, 0, 0); scale 0.5 }
  primitive p20 = sphere { center (20, 0, 0); scale 0.5 }
  primitive p21 = sphere { center (21, 0, 0); scale 0.5 }
  primitive p22 = sphere { center (22, 0, 0); scale 0.5 }
  primitive p23 = sphere { center (23, 0, 0); scale 0.5 }
  primitive p24 = sphere { center (24, 0, 0); scale 0.5 }
  primitive p25 = sphere { center (25, 0, 0); scale 0.5 }
  primitive p26 = sphere { center (26, 0, 0); scale 0.5 }
  primitive p27 = sphere { center (27, 0, 0); scale 0.5 }
  primitive p28 = sphere { center (28, 0, 0); scale 0.5 }
  primitive p29 = sphere { center (29, 0, 0); scale 0.5 }
  primitive p30 = sphere { center (30, 0, 0); scale 0.5 }
  primitive p31 = sphere { center (31, 0, 0); scale 0.5 }
  primitive p32 = sphere { center (32, 0, 0); scale 0.5 }
  primitive p33 = sphere { center (33, 0, 0); scale 0.5 }
  primitive p34 = sphere { center (34, 0, 0); scale 0.5 }
  primitive p35 = sphere { center (35, 0, 0); scale 0.5 }
  primitive p36 = sphere { center (36, 0, 0); scale 0.5 }
  primitive p37 = sphere { center (37, 0, 0); scale 0.5 }
  primitive p38 = sphere { center (38, 0, 0); scale 0.5 }
  primitive p39 = sphere { center (39, 0, 0); scale 0.5 }
  primitive p40 = sphere { center (40, 0, 0); scale 0.5 }
  primitive p41 = sphere { center (41, 0, 0); scale 0.5 }
  primitive p42 = sphere { center (42, 0, 0); scale 0.5 }
  primitive p43 = sphere { center (43, 0, 0); scale 0.5 }
  primitive p44 = sphere { center (44, 0, 0); scale 0.5 }
  primitive p45 = sphere { center (45, 0, 0); scale 0.5 }
  primitive p46 = sphere { center (46, 0, 0); scale 0.5 }
  primitive p47 = sphere { center (47, 0, 0); scale 0.5 }
  primitive p48 = sphere { center (48, 0, 0); scale 0.5 }
  primitive p49 = sphere { center (49, 0, 0); scale 0.5 }
  primitive p50 = sphere { center (50, 0, 0); scale 0.5 }
  primitive p51 = sphere { center (51, 0, 0); scale 0.5 }
  primitive p52 = sphere { center (52, 0, 0); scale 0.5 }
  primitive p53 = sphere { center (53, 0, 0); scale 0.5 }
  primitive p54 = sphere { center (54, 0, 0); scale 0.5 }
  primitive p55 = sphere { center (55, 0, 0); scale 0.5 }
  primitive p56 = sphere { center (56, 0, 0); scale 0.5 }
  primitive p57 = sphere { center (57, 0, 0); scale 0.5 }
  primitive p58 = sphere { center (58, 0, 0); scale 0.5 }
  primitive p59 = sphere { center (59, 0, 0); scale 0.5 }
  primitive p60 = sphere { center (60, 0, 0); scale 0.5 }
  primitive p61 = sphere { center (61, 0, 0); scale 0.5 }
  primitive p62 = sphere { center (62, 0, 0); scale 0.5 }
  primitive p63 = sphere { center (63, 0, 0); scale 0.5 }
  primitive p64 = sphere { center (64, 0, 0); scale 0.5 }
  primitive p65 = sphere { center (65, 0, 0); scale 0.5 }
  display p0 + p1 + p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9 + p10 + p11 + p12 + p13 + p14 + p15 + p16 + p17 + p18 + p19 + p20 + p21 + p22 + p23 + p24 + p25 + p26 + p27 + p28 + p29 + p30 + p31 + p32 + p33 + p34 + p35 + p36 + p37 + p38 + p39 + p40 + p41 + p42 + p43 + p44 + p45 + p46 + p47 + p48 + p49 + p50 + p51 + p52 + p53 + p54 + p55 + p56 + p57 + p58 + p59 + p60 + p61 + p62 + p63 + p64 made_of m
  display p0 + p1 + p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9 + p10 + p11 + p12 + p13 + p14 + p15 + p16 + p17 + p18 + p19 + p20 + p21 + p22 + p23 + p24 + p25 + p26 + p27 + p28 + p29 + p30 + p31 + p32 + p33 + p34 + p35 + p36 + p37 + p38 + p39 + p40 + p41 + p42 + p43 + p44 + p45 + p46 + p47 + p48 + p49 + p50 + p51 + p52 + p53 + p54 + p55 + p56 + p57 + p58 + p59 + p60 + p61 + p62 + p63 + p64 + p65 made_of m
}

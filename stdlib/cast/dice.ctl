// Dice: a die with rounded corners, edge 1, resting on y = 0 (its centre at
// (0, 0.5, 0)), its pips sunk into the faces. Opposite faces add up to seven:
// 1 on top (+y), 6 underneath, 2 toward +z (the front, heading 0), 5 at the back,
// 3 toward +x, 4 toward -x. Cast as many as you like, and paint one with a scheme:
//   cast red_die = die { scheme ivory = plastic_red; pivot (0, 0.5, 0) }
// A die tumbles about its centre: give it that pivot and key its tilt and heading.
import "stdlib/materials.ctl"

model die {
  primitive block = cube { center (0, 0.5, 0) }
  primitive round = sphere { center (0, 0.5, 0); scale 0.8 }
  primitive core = cube { center (0, 0.5, 0); scale 0.96 }
  primitive one = sphere { center (0, 1, 0); scale 0.09 }
  primitive six_1 = sphere { center (-0.25, 0, -0.25); scale 0.09 }
  primitive six_2 = sphere { center (-0.25, 0, 0); scale 0.09 }
  primitive six_3 = sphere { center (-0.25, 0, 0.25); scale 0.09 }
  primitive six_4 = sphere { center (0.25, 0, -0.25); scale 0.09 }
  primitive six_5 = sphere { center (0.25, 0, 0); scale 0.09 }
  primitive six_6 = sphere { center (0.25, 0, 0.25); scale 0.09 }
  primitive two_1 = sphere { center (-0.25, 0.75, 0.5); scale 0.09 }
  primitive two_2 = sphere { center (0.25, 0.25, 0.5); scale 0.09 }
  primitive five_1 = sphere { center (0, 0.5, -0.5); scale 0.09 }
  primitive five_2 = sphere { center (-0.25, 0.25, -0.5); scale 0.09 }
  primitive five_3 = sphere { center (-0.25, 0.75, -0.5); scale 0.09 }
  primitive five_4 = sphere { center (0.25, 0.25, -0.5); scale 0.09 }
  primitive five_5 = sphere { center (0.25, 0.75, -0.5); scale 0.09 }
  primitive three_1 = sphere { center (0.5, 0.75, -0.25); scale 0.09 }
  primitive three_2 = sphere { center (0.5, 0.5, 0); scale 0.09 }
  primitive three_3 = sphere { center (0.5, 0.25, 0.25); scale 0.09 }
  primitive four_1 = sphere { center (-0.5, 0.25, -0.25); scale 0.09 }
  primitive four_2 = sphere { center (-0.5, 0.25, 0.25); scale 0.09 }
  primitive four_3 = sphere { center (-0.5, 0.75, -0.25); scale 0.09 }
  primitive four_4 = sphere { center (-0.5, 0.75, 0.25); scale 0.09 }
  display block * round - (one + six_1 + six_2 + six_3 + six_4 + six_5 + six_6 + two_1 + two_2 + five_1 + five_2 + five_3 + five_4 + five_5 + three_1 + three_2 + three_3 + four_1 + four_2 + four_3 + four_4) made_of ivory
  display (one + six_1 + six_2 + six_3 + six_4 + six_5 + six_6 + two_1 + two_2 + five_1 + five_2 + five_3 + five_4 + five_5 + three_1 + three_2 + three_3 + four_1 + four_2 + four_3 + four_4) * core made_of matt_black
}

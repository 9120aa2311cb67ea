// 'ease' with 'method law': one constant acceleration cannot speed up and slow down.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere {}
  display b made_of red
}
cast chief = ball {}
track lane = polyline (0, 0) (40, 0)
path chief on lane { ease 20 frames for 25% method law }

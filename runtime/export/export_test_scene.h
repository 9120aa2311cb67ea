// A small animation table for the exporters' tests, built in code (the runtime's tests
// link no compiler): a camera that zooms, a point light that flashes, and a cast member
// — a box with a ball cut out of it, in two poses — that moves, turns, squashes, leaves
// the picture at frame 4 and has its colour keyed.
#pragma once

#include "table/table.h"

namespace ctl::runtime {

inline table::Table exportTestTable() {
  table::Table t;
  t.title = "export test";
  t.firstFrame = 1;
  t.lastFrame = 5;
  t.fps = 25;
  t.width = 100;
  t.objects = {{1, table::ObjectKind::Camera, "cam", "-"},
               {2, table::ObjectKind::Light, "lamp", "-"},
               {3, table::ObjectKind::Cast, "bot", "block"}};
  t.shots = {{"cam", 1, 5}};
  table::Material red;
  red.name = "red";
  red.colour = {1, 0, 0};
  red.reflection = 0.3;
  table::Material glass;
  glass.name = "glass";
  glass.colour = {0.9, 0.9, 1};
  glass.translucency = 0.8;
  glass.refraction = 1.4;
  t.models.materials = {glass, red};
  table::Model block;
  block.name = "block";
  table::Primitive box, ball;
  box.name = "box";
  box.shape = table::Shape::Cube;
  ball.name = "ball";
  ball.shape = table::Shape::Sphere;
  ball.centre = {0, 0.5, 0};
  ball.scale = {0.4, 0.4, 0.4};
  block.primitives = {box, ball};
  table::CsgTree cut;
  table::csgCombine(cut, table::CsgOp::Difference, table::csgLeaf(cut, 0), table::csgLeaf(cut, 1));
  block.displays = {{"red", cut}};
  table::Model ball2;
  ball2.name = "ballpose";
  ball2.primitives = {ball};
  table::CsgTree whole;
  table::csgLeaf(whole, 0);
  ball2.displays = {{"glass", whole}};
  t.models.models = {block, ball2};
  table::LightInfo lamp;
  lamp.object = 2;
  t.models.lights = {lamp};
  table::CastInfo bot;
  bot.object = 3;
  bot.pivot = {0, 0.5, 0};
  t.models.cast = {bot};
  for (int f = 1; f <= 5; ++f) {
    table::Row cam;
    cam.frame = f;
    cam.object = 1;
    cam.position = {0, 2, -10};
    cam.tilt = -5;
    cam.zoom = 40 + f;
    table::Row lamp;
    lamp.frame = f;
    lamp.object = 2;
    lamp.position = {3, 8, -4};
    lamp.intensity = f % 2 ? 1.0 : 0.2;
    table::Row bot;
    bot.frame = f;
    bot.object = 3;
    bot.position = {0.5 * f, 0, 1};
    bot.heading = 10.0 * f;
    bot.pose = f == 5 ? "ballpose" : "block";
    bot.squash = f == 2 ? 0.8 : 1.0;
    bot.squashAxis = {0, 1, 0};
    bot.visible = f != 4;
    bot.colours = {{"red", {0.2 * f, 0, 0}}};
    t.rows.insert(t.rows.end(), {cam, lamp, bot});
  }
  return t;
}

}  // namespace ctl::runtime

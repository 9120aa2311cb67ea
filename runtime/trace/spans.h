// Where a ray is inside a solid: a sorted list of disjoint parameter intervals, each
// with the surface crossings that bound it. Shapes produce span lists (shapes.h),
// CSG combines them (csg.h), the tracer takes the first crossing it needs.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "runtime/trace/scene.h"

namespace ctl::runtime {

// The points origin + t * direction. The direction need not be unit length. An affine
// map applied to origin and direction leaves the t of every point unchanged, so spans
// of primitives in different spaces combine on one common t.
struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};
};

// One crossing of a solid's surface. Spans reaching infinity (planes) end in crossings
// at t = ±infinity, which are never reported as hits.
struct Boundary {
  double t = 0.0;
  Vec3 normal{0.0};  // the solid's outward normal, in the unit space of primitive `leaf`
                     // (a gradient: not normalised; map to the world by the inverse
                     // transpose of that primitive's world-from-unit matrix)
  int leaf = -1;     // the primitive whose surface this is (index into Model::primitives)
};

struct Span {
  Boundary in;  // in.t < out.t; the ray is inside the solid between them
  Boundary out;
};

// A small vector of spans: the first few live inline, more go to the heap. Spans are
// kept sorted by t and disjoint by whoever fills the list.
class SpanList {
 public:
  static constexpr std::size_t kInline = 8;

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void clear() {
    size_ = 0;
    heap_.clear();
  }
  void push_back(const Span& s) {
    if (size_ < kInline) {
      inline_[size_] = s;
    } else {
      if (size_ == kInline) heap_.assign(inline_.begin(), inline_.end());
      heap_.push_back(s);
    }
    ++size_;
  }
  void pop_back() {
    if (size_ > kInline) heap_.pop_back();
    if (size_ == kInline + 1) heap_.clear();
    --size_;
  }
  const Span* data() const { return size_ > kInline ? heap_.data() : inline_.data(); }
  Span* data() { return size_ > kInline ? heap_.data() : inline_.data(); }
  const Span& operator[](std::size_t i) const { return data()[i]; }
  Span& operator[](std::size_t i) { return data()[i]; }
  const Span& front() const { return data()[0]; }
  const Span& back() const { return data()[size_ - 1]; }
  Span& back() { return data()[size_ - 1]; }
  const Span* begin() const { return data(); }
  const Span* end() const { return data() + size_; }

 private:
  std::array<Span, kInline> inline_{};
  std::vector<Span> heap_;
  std::size_t size_ = 0;
};

}  // namespace ctl::runtime

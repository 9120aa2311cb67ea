// Where a ray is inside a solid: a sorted list of disjoint parameter intervals, each
// with the surface crossings that bound it. Shapes produce span lists (shapes.h),
// CSG combines them (csg.h), the tracer takes the first crossing it needs.
#pragma once

#include <cstddef>
#include <memory>
#include <type_traits>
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
// kept sorted by t and disjoint by whoever fills the list. The inline storage is left
// uninitialised and only the spans in use are copied: zero-filling its 672 bytes three
// times per CSG node per ray was most of the tracer's time (perf, issue 11).
class SpanList {
 public:
  static constexpr std::size_t kInline = 8;

  SpanList() = default;
  SpanList(const SpanList& o) : heap_(o.heap_), size_(o.size_) { copyInline(o); }
  SpanList(SpanList&& o) noexcept : heap_(std::move(o.heap_)), size_(o.size_) {
    copyInline(o);
    o.size_ = 0;
  }
  SpanList& operator=(const SpanList& o) {
    if (this != &o) {
      heap_ = o.heap_;
      size_ = o.size_;
      copyInline(o);
    }
    return *this;
  }
  SpanList& operator=(SpanList&& o) noexcept {
    if (this != &o) {
      heap_ = std::move(o.heap_);
      size_ = o.size_;
      copyInline(o);
      o.size_ = 0;
    }
    return *this;
  }
  ~SpanList() = default;

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void clear() {
    size_ = 0;
    heap_.clear();
  }
  void push_back(const Span& s) {
    if (size_ < kInline) {
      std::construct_at(&inline_.spans[size_], s);
    } else {
      if (size_ == kInline) heap_.assign(inline_.spans, inline_.spans + kInline);
      heap_.push_back(s);
    }
    ++size_;
  }
  // Appends a span to be filled in place: writing its fields straight into the list
  // avoids building a Span on the stack from small stores and copying it with wide
  // loads, a store-forwarding stall that was 6% of a frame (perf, issue 11).
  Span& append() {
    if (size_ < kInline) return *std::construct_at(&inline_.spans[size_++]);
    if (size_ == kInline) heap_.assign(inline_.spans, inline_.spans + kInline);
    ++size_;
    return heap_.emplace_back();
  }
  void pop_back() { truncate(size_ - 1); }
  // Keeps the first n spans (n <= size()).
  void truncate(std::size_t n) {
    if (size_ > kInline && n <= kInline) {  // back inline: the heap holds the current spans
      for (std::size_t i = 0; i < n; ++i) std::construct_at(&inline_.spans[i], heap_[i]);
      heap_.clear();
    } else if (n > kInline) {
      heap_.resize(n);
    }
    size_ = n;
  }
  const Span* data() const { return size_ > kInline ? heap_.data() : inline_.spans; }
  Span* data() { return size_ > kInline ? heap_.data() : inline_.spans; }
  const Span& operator[](std::size_t i) const { return data()[i]; }
  Span& operator[](std::size_t i) { return data()[i]; }
  const Span& front() const { return data()[0]; }
  const Span& back() const { return data()[size_ - 1]; }
  Span& back() { return data()[size_ - 1]; }
  const Span* begin() const { return data(); }
  const Span* end() const { return data() + size_; }

 private:
  // Span is trivially copyable and destructible: the spans in use are copied whole.
  static_assert(std::is_trivially_copyable_v<Span> && std::is_trivially_destructible_v<Span>);
  void copyInline(const SpanList& o) {
    if (size_ <= kInline)
      for (std::size_t i = 0; i < size_; ++i)
        std::construct_at(&inline_.spans[i], o.inline_.spans[i]);
  }
  union Storage {
    Storage() {}  // no member is initialised: the spans are constructed as they are pushed
    Span spans[kInline];
  };
  Storage inline_;
  std::vector<Span> heap_;
  std::size_t size_ = 0;
};

}  // namespace ctl::runtime

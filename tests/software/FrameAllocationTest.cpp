// A frame allocates nothing once the renderer has drawn one (docs/performance.md): the
// image, the per-frame vertex data and each thread's band buffers are reused. Its own test
// binary: it replaces the global operator new to count the calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "TestScenes.hpp"

namespace {
std::atomic<long> gAllocations{0};
}  // namespace

// These replacements are the allocator: new takes from malloc, delete gives back to free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return ::operator new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t align = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return ::operator new(n, a);
}
// Every form is replaced, so that none of the runtime's (a sanitizer's among them) hands
// out a block that these deletes give to free.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept {
  return ::operator new(n, t);
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t align = static_cast<std::size_t>(a);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t& t) noexcept {
  return ::operator new(n, a, t);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace phongdiff::software {
namespace {

scene::Scene sphereScene() {
  scene::Scene s = test::makeScene(160, 120);
  scene::Material m;  // ambient, diffuse and a highlight
  m.n = 20.0;
  test::addSphere(s, {0.1, -0.05, -3}, 1.0, 40, 60, m);
  s.lights.push_back({{2, 3, 1}, glm::dvec3(1), std::nullopt});
  return s;
}

// One thread: every band is drawn by the same thread in every frame, so that after the
// first frame its buffers hold the largest band. (With more threads each thread's buffers
// grow until it has drawn the largest band once.)
long allocationsInLaterFrames(const scene::RenderOptions& options, Precision precision) {
  const scene::Scene s = sphereScene();
  SoftwareRenderer r(precision);
  r.prepare(s, options);
  core::Image image;
  r.renderInto(image);
  const long before = gAllocations.load();
  for (int frame = 0; frame < 3; ++frame) r.renderInto(image);
  return gAllocations.load() - before;
}

TEST(FrameAllocation, NoAllocationAfterTheFirstFrame) {
  long counted = 0;
  for (const scene::Shading shading :
       {scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat})
    for (const scene::Visibility visibility :
         {scene::Visibility::ZBuffer, scene::Visibility::Painter})
      for (const Precision precision : {Precision::Float, Precision::Double}) {
        scene::RenderOptions o;
        o.threads = 1;
        o.shading = shading;
        o.visibility = visibility;
        EXPECT_EQ(allocationsInLaterFrames(o, precision), 0)
            << static_cast<int>(shading) << " " << static_cast<int>(visibility) << " "
            << (precision == Precision::Float ? "float" : "double");
        ++counted;
      }
  EXPECT_EQ(counted, 12);
}

// The counter sees the renderer's allocations at all: preparing allocates.
TEST(FrameAllocation, TheCounterSeesAllocations) {
  const long before = gAllocations.load();
  SoftwareRenderer r;
  r.prepare(sphereScene(), scene::RenderOptions{});
  EXPECT_GT(gAllocations.load() - before, 10);
}

}  // namespace
}  // namespace phongdiff::software

// Mutation fuzzing of the mesh readers: valid files of every format with bytes flipped,
// cut, duplicated and counts set to extremes. Each outcome must be a mesh or one
// InputError: never a crash, another exception or a hang. PHONGDIFF_FUZZ_ITERATIONS
// runs more (the sanitizer build is where a long run pays off).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

int iterations() {
  const char* text = std::getenv("PHONGDIFF_FUZZ_ITERATIONS");
  return text != nullptr ? std::max(1, std::atoi(text)) : 200;
}

std::string binaryPly() {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
      "property uchar blue\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const auto& v : xyz) {
    s.append(reinterpret_cast<const char*>(v), sizeof v);
    s.append("\x10\x80\xff", 3);
  }
  const std::int32_t faces[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& f : faces) {
    s.push_back(3);
    s.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  return s;
}

std::string binaryStl() {
  std::string s(80, ' ');
  const std::uint32_t count = 2;
  s.append(reinterpret_cast<const char*>(&count), 4);
  const float facets[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                               {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (const auto& f : facets) {
    s.append(reinterpret_cast<const char*>(f), sizeof f);
    s.append(2, '\0');
  }
  return s;
}

struct Seed {
  std::string name;
  std::string bytes;
};

std::vector<Seed> seeds() {
  return {
      {"m.obj",
       "# quad\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf -1 -2 -3\n"
       "vt 0 0\nf 1/1 2/1 3/1\nf 1//1 2//1 3//1\n"},
      {"m.off",
       "COFF\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n"
       "0 1 0 10 10 10 255\n3 0 1 2\n4 0 1 2 3\n"},
      {"m.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"},
      {"b.ply", binaryPly()},
      // The forms read since: w, empty corner parts, '\' continuations; glued OFF counts;
      // PLY triangle strips.
      {"w.obj", "v 0 0 0 1\nv 1 0 0 0.5\nv 1 \\\r\n1 0\nv 0 1 0\nf 1// 2/1/ \\\n3/ 4\nf 1 2\n"},
      {"g.off", "\tOFF4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 0.5 0.5 0.5 1\n"},
      {"s.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
       "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
       "end_header\n0 0 0\n0 1 0\n1 0 0\n1 1 0\n6 0 1 2 3 -1 0\n"},
      {"m.stl",
       "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n"
       "  vertex 0 1 0\n endloop\nendfacet\nendsolid t\n"},
      {"b.stl", binaryStl()},
  };
}

std::string mutate(std::string s, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n)(rng); };
  const int edits = 1 + static_cast<int>(pick(3));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = pick(s.size() - 1);
    switch (pick(6)) {
      case 0:  // flip a bit
        s[at] = static_cast<char>(s[at] ^ (1 << pick(7)));
        break;
      case 1:  // cut
        s.resize(at);
        break;
      case 2:  // an extreme 32-bit value
        if (at + 4 <= s.size()) {
          static const std::uint32_t kExtremes[] = {0xffffffffu, 0x7fffffffu, 0x80000000u,
                                                    2000000000u, 255u,        0u};
          const std::uint32_t v = kExtremes[pick(5)];
          s.replace(at, 4, reinterpret_cast<const char*>(&v), 4);
        }
        break;
      case 3: {  // a big or odd number in text
        static const char* const kNumbers[] = {"4294967295", "99999999999", "-1",       "nan",
                                               "1e400",      "0",           "268435456"};
        s.insert(at, kNumbers[pick(6)]);
        break;
      }
      case 4:  // duplicate a span
        s.insert(at, s.substr(pick(s.size() - 1), pick(64)));
        break;
      default:  // a random byte
        s[at] = static_cast<char>(pick(255));
        break;
    }
  }
  return s;
}

TEST(MeshMutation, EveryMutatedFileGivesAMeshOrOneInputError) {
  const phongdiff::test::TempDir dir;
  std::mt19937 rng(20261215);
  int refused = 0;
  int read = 0;
  for (const Seed& seed : seeds()) {
    const std::string path = dir.file(seed.name);
    dir.write(seed.name, seed.bytes);
    ASSERT_NO_THROW(importMesh(path)) << seed.name << " must be valid before mutation";
    for (int i = 0; i < iterations(); ++i) {
      const std::string bytes = mutate(seed.bytes, rng);
      dir.write(seed.name, bytes);
      // On a failure, the input to reproduce it with.
      SCOPED_TRACE(seed.name + " mutation " + std::to_string(i) + ": " +
                   ::testing::PrintToString(bytes));
      try {
        const Mesh m = importMesh(path);
        for (const glm::uvec3& t : m.triangles)
          ASSERT_LT(std::max({t.x, t.y, t.z}), m.positions.size());
        ++read;
      } catch (const core::InputError& e) {
        const std::string what = e.what();
        ASSERT_EQ(what.rfind(path + ": ", 0), 0u) << what;
        ASSERT_THAT(what, Not(HasSubstr("\n"))) << what;
        // Assimp reports its own bad_alloc as an error: a runaway allocation all the same.
        ASSERT_THAT(what, Not(HasSubstr("bad_alloc"))) << what;
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(read, 0);
}

}  // namespace
}  // namespace phongdiff::scene

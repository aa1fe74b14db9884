#pragma once
// One input of each fuzz target, shared by the libFuzzer entry points (fuzz/*Fuzzer.cpp)
// and by the regression test that replays the seed corpora and the saved crashes
// (tests/fuzz). Each function feeds the bytes to one input surface and returns whether
// it was accepted or refused with core::InputError; any other exception escapes, and a
// broken promise about an accepted input (a bad index, a non-finite pixel) throws
// BrokenPromise, so that libFuzzer reports it as a crash and the test as a failure.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace phongdiff::fuzz {

using Bytes = std::span<const std::uint8_t>;

enum class Outcome { kAccepted, kRefused };

class BrokenPromise : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Once per process, before the first input: a small memory budget (refusals well below
// the fuzzer's rss limit) and the scratch directory with the scene target's mesh files.
void setUpFuzzing();

Outcome sceneLoaderInput(Bytes data);  // scene JSON -> loadScene(path), render 16x16
Outcome objReaderInput(Bytes data);    // parseObj
Outcome offReaderInput(Bytes data);    // parseOff
Outcome meshImportInput(Bytes data);   // byte 0 picks .ply (even) or .stl (odd), importMesh
Outcome pngReaderInput(Bytes data);    // readImage on a .png file
Outcome exrReaderInput(Bytes data);    // readImage on a .exr file

struct Target {
  std::string name;  // fuzz/corpus/<name>, tests/fuzz_regressions/<name>, fuzz_<name>
  Outcome (*run)(Bytes);
};
const std::vector<Target>& allTargets();

// The memory budget the fuzzers and the replay test run with.
inline constexpr std::uint64_t kFuzzMemoryBudget = std::uint64_t(256) << 20;

}  // namespace phongdiff::fuzz

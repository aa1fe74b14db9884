// libFuzzer entry point; the input's handling is meshImportInput (fuzz/FuzzInputs.hpp).
#include "FuzzInputs.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  phongdiff::fuzz::setUpFuzzing();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  phongdiff::fuzz::meshImportInput({data, size});
  return 0;
}

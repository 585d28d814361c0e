// libFuzzer harness: the Gmsh MSH 4.1 reader (ASCII and binary) and the mesh checks it ends with.
#include "fuzz_common.hpp"
#include "mesh/Hotm_GmshReader.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hotm::fuzz::init(".msh");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = hotm::fuzz::writeScratch(data, size, ".msh");
  try {
    hotm::TetMesh mesh = hotm::readGmshFile(path);
    (void)mesh;
  } catch (const hotm::Error&) {
  } catch (const std::exception& e) {
    hotm::fuzz::internalError(e.what());
  }
  return 0;
}

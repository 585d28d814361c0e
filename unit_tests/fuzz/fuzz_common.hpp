#pragma once
// Shared by the libFuzzer harnesses: the readers under test take a file name, so each input is written to one
// scratch file per process (in /dev/shm when it exists: no disk traffic at 10^5 executions a second).
// An hotm::Error (or the exception type a reader documents) is the reader refusing the input: fine. Anything
// else escaping a reader is what the driver reports as an internal error (exit 10), so the harness aborts on
// it and libFuzzer records the input as a crash.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_Initialize.hpp"

namespace hotm::fuzz {

inline const std::string& scratchFile(const char* suffix) {
  static const std::string path = [&] {
    const std::string dir = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    return dir + "/hotm_fuzz_" + std::to_string(::getpid()) + suffix;
  }();
  return path;
}

inline const std::string& writeScratch(const uint8_t* data, size_t size, const char* suffix) {
  const std::string& path = scratchFile(suffix);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  return path;
}

[[noreturn]] inline void internalError(const char* what) {
  std::fprintf(stderr, "hotm fuzz: an exception that is not hotm::Error escaped the reader: %s\n", what);
  std::abort();
}

// Initialises libhotm once and removes the scratch file at exit.
inline void init(const char* suffix) {
  hotm::initialize();
  static std::string path = scratchFile(suffix);
  std::atexit([] { std::remove(path.c_str()); });
}

}  // namespace hotm::fuzz

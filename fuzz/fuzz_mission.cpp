// libFuzzer target for the mission-file loader: any input must either load or throw
// io::InputError. Every other exception, crash, leak or undefined behaviour is a finding.
// Built and run by fuzz/build_and_run.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "liftoff/io/mission_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)liftoff::io::parse_mission(text, "fuzz.yaml");
  } catch (const liftoff::io::InputError&) {
    // bad input, reported cleanly: fine
  }
  return 0;
}
